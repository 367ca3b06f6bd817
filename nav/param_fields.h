#pragma once
// One field list per parameter struct, as Drake's Serialize() (systems/sensors/camera_config.h
// there): each struct's static `fields(self, visitor)` names every member once, with its key, its
// unit and the values it accepts, and every consumer walks that list. validate() walks it with
// ParamChecker below; the scenario loader in sim/ walks it with a visitor that reads YAML, so that
// a bound is written once and a file is checked exactly as the struct is. Nothing here knows YAML.
//
// A field list calls, in order:
//   v.number(key, member, unit, bounds[, access])  a double, float or int member
//   v.flag(key, member[, access])                  a bool member
//   v.choice(key, member, choices)                 an enumeration member and its names (an array)
//   v.group(key, member[, access])                 a nested parameter struct, by its own list
//   v.check(key, value, ok, rule)                  a rule across fields, after the fields it uses
// `self` is const for checking and not for loading; visitors take the members by reference.

#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>
#include <type_traits>

namespace corridor::nav {

/// The unit a field is held in. It documents the field, and it says how files and messages write
/// the field (see heldPerWritten()).
enum class Unit {
  kNone,                 ///< a count, a fraction, a log-odds, a switch
  kMetres,               ///< m
  kSeconds,              ///< s
  kRadians,              ///< rad, written in degrees (keys ending in _deg)
  kDegrees,              ///< deg
  kMetresPerSecond,      ///< m/s
  kRadiansPerSecond,     ///< rad/s, written in deg/s (keys ending in _deg_s)
  kHertz,                ///< 1/s
  kPixels,               ///< px
  kWattsPerSquareMetre,  ///< W/m^2
};

/// The factor from the unit a field is written in (files, messages) to the unit it is held in:
/// angles and turn rates are held in radians and written in degrees, everything else is written
/// as held.
[[nodiscard]] constexpr double heldPerWritten(Unit unit) {
  return unit == Unit::kRadians || unit == Unit::kRadiansPerSecond ? std::numbers::pi / 180.0
                                                                    : 1.0;
}

/// The values a number field accepts: finite ones within an interval, in the unit it is held in.
/// Integer fields take closed bounds only.
struct Bounds {
  double min = -std::numeric_limits<double>::infinity();  ///< lower end (-inf: none)
  double max = std::numeric_limits<double>::infinity();   ///< upper end (+inf: none)
  bool min_exclusive = false;                             ///< min itself is refused
  bool max_exclusive = false;                             ///< max itself is refused

  /// Any finite value.
  static constexpr Bounds finite() { return {}; }
  /// (a, inf).
  static constexpr Bounds above(double a) { return {a, kInf, true, false}; }
  /// [a, inf).
  static constexpr Bounds atLeast(double a) { return {a, kInf, false, false}; }
  /// (-inf, b).
  static constexpr Bounds below(double b) { return {-kInf, b, false, true}; }
  /// [a, b].
  static constexpr Bounds closed(double a, double b) { return {a, b, false, false}; }
  /// (a, b).
  static constexpr Bounds open(double a, double b) { return {a, b, true, true}; }
  /// (a, b].
  static constexpr Bounds openClosed(double a, double b) { return {a, b, true, false}; }
  /// [a, b).
  static constexpr Bounds closedOpen(double a, double b) { return {a, b, false, true}; }

  /// True when `value` is finite and within the interval.
  [[nodiscard]] bool contains(double value) const {
    if (!std::isfinite(value)) return false;
    if (min_exclusive ? !(value > min) : !(value >= min)) return false;
    return max_exclusive ? value < max : value <= max;
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

/// The rule `bounds` states, worded as the YAML loaders word theirs ("must lie in (0, 1]",
/// "must be > 0", "must be finite"), its ends written in `unit`'s written unit; `integral` prints
/// them in full (1000000, not 1e+06).
[[nodiscard]] std::string describe(const Bounds& bounds, Unit unit, bool integral);

/// A number as messages print it: the shortest of fixed and scientific forms ("0.75", "1e-06"),
/// or in full when `integral`.
[[nodiscard]] std::string formatValue(double value, bool integral = false);

/// Whether a file may set a field.
enum class Access {
  kFile,  ///< a key of the file formats as well as a member
  /// Set by code only (a constant of a model, or taken from another spec, such as the robot's
  /// footprint): files cannot name it, so a key of that name stays an unknown key. Every field
  /// of a code-only group is code-only.
  kCodeOnly,
};

/// One value of an enumeration field and the name files give it.
template <class E>
struct Choice {
  std::string_view name;  ///< as files write it
  E value;                ///< the member's value
};

/// The visitor behind every validate(): throws std::invalid_argument at the first field outside
/// its bounds, or rule broken, naming the key path from the struct checked and the rule
/// ("NdParams.sectors: must lie in [8, 3600], got 2"). Allocates only to fail.
class ParamChecker {
 public:
  /// `root` names the struct checked (the first part of every key path); it must outlive this.
  explicit ParamChecker(std::string_view root) : key_(root) {}

  /// Checks a number against its bounds.
  template <class T>
  void number(std::string_view key, const T& value, Unit unit, const Bounds& bounds,
              Access = Access::kFile) {
    const auto held = static_cast<double>(value);
    if (bounds.contains(held)) return;
    constexpr bool kIntegral = std::is_integral_v<T>;
    fail(key, describe(bounds, unit, kIntegral) + ", got " +
                  formatValue(held / heldPerWritten(unit), kIntegral));
  }

  /// Any bool is valid.
  void flag(std::string_view, const bool&, Access = Access::kFile) {}

  /// Checks that an enumeration holds one of its named values.
  template <class E, std::size_t N>
  void choice(std::string_view key, const E& value, const Choice<E> (&choices)[N]) {
    std::string names;
    for (const Choice<E>& c : choices) {
      if (c.value == value) return;
      names += (names.empty() ? "" : ", ") + std::string(c.name);
    }
    fail(key, "must be one of " + names + ", got " +
                  formatValue(static_cast<double>(static_cast<int>(value)), true));
  }

  /// Checks a nested struct through its own field list, its keys under `key`.
  template <class P>
  void group(std::string_view key, const P& part, Access = Access::kFile) {
    ParamChecker inner(this, key);
    P::fields(part, inner);
  }

  /// Fails at `key` with `rule` unless `ok`.
  template <class T>
  void check(std::string_view key, const T& value, bool ok, std::string_view rule) {
    if (!ok) {
      fail(key, std::string(rule) + ", got " +
                    formatValue(static_cast<double>(value), std::is_integral_v<T>));
    }
  }

 private:
  ParamChecker(const ParamChecker* parent, std::string_view key) : parent_(parent), key_(key) {}
  // The one place a parameter check fails: "Root.group.key: problem".
  [[noreturn]] void fail(std::string_view key, const std::string& problem) const;

  const ParamChecker* parent_ = nullptr;
  std::string_view key_;
};

/// The body of each validate(): checks every field of `params` through its field list, key paths
/// starting at `root` (the struct's name).
template <class P>
void checkFields(const P& params, std::string_view root) {
  ParamChecker checker(root);
  P::fields(params, checker);
}

/// True when `Self` is `P` or `const P`: the two ways a field list is walked.
template <class Self, class P>
concept FieldsOf = std::is_same_v<std::remove_const_t<Self>, P>;

}  // namespace corridor::nav
