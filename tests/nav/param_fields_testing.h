#pragma once
// Pins a parameter struct's field list (nav/param_fields.h) against an expectation written in the
// test from the old code (the bounds the YAML loader and validate() each checked before they
// shared one list): every member is visited exactly once, under its key, and validate() accepts
// each end of its range and refuses the nearest value past it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "nav/param_fields.h"

namespace corridor::testing {

/// The number of members of an aggregate: the most initialisers its braces take. It catches a
/// member added to a struct but not to its field list.
struct AnyMember {
  template <class T>
  operator T() const;  // declared only: used in unevaluated braces
};
template <class T, class... Members>
constexpr std::size_t memberCount() {
  if constexpr (requires { T{Members{}..., AnyMember{}}; }) {
    return memberCount<T, Members..., AnyMember>();
  } else {
    return sizeof...(Members);
  }
}

/// An interval as the old code wrote it, in the unit the member holds.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
};
/// "(lo, hi]" and the like: `open` is '(' or '[' and `close` is ')' or ']'.
inline Range range(char open, double lo, double hi, char close) {
  return {lo, hi, open == '(', close == ')'};
}
/// (lo, inf).
inline Range greaterThan(double lo) {
  return range('(', lo, std::numeric_limits<double>::infinity(), ')');
}
/// [lo, inf).
inline Range atLeast(double lo) {
  return range('[', lo, std::numeric_limits<double>::infinity(), ')');
}
/// (-inf, hi).
inline Range lessThan(double hi) {
  return range('(', -std::numeric_limits<double>::infinity(), hi, ')');
}
/// Any finite value.
inline Range anyFinite() { return {}; }

/// What a visit is.
enum class Kind { kNumber, kFlag, kChoice, kGroup };

/// One expected member of `P`: its key, how the list visits it, where it is and, for a number,
/// its range and how to set it.
template <class P>
struct Expected {
  std::string key;
  Kind kind = Kind::kNumber;
  const void* (*address)(const P&) = nullptr;
  void (*set)(P&, double) = nullptr;
  Range range;
  bool integral = false;
  bool single = false;  // a float member: steps are float steps
  /// An end a cross-field rule rules out (no valid struct has a value just inside it): only the
  /// value past it is probed.
  bool lo_ruled = false;
  /// Moves other fields out of the way of a probe at the low end (a rule relating them).
  void (*make_room)(P&) = nullptr;
};

/// `e`, its low end ruled out by a cross-field rule (see Expected::lo_ruled).
template <class P>
Expected<P> lowEndRuled(Expected<P> e) {
  e.lo_ruled = true;
  return e;
}
/// `e`, with `make_room` run before its low end is probed (see Expected::make_room).
template <class P>
Expected<P> withRoom(Expected<P> e, std::type_identity_t<void (*)(P&)> make_room) {
  e.make_room = make_room;
  return e;
}

/// An expected flag, choice or group member.
template <class P>
Expected<P> expectedMember(std::string key, Kind kind, const void* (*address)(const P&)) {
  Expected<P> e;
  e.key = std::move(key);
  e.kind = kind;
  e.address = address;
  return e;
}
/// An expected number member.
template <class P>
Expected<P> expectedNumber(std::string key, const void* (*address)(const P&),
                           void (*set)(P&, double), Range range, bool integral, bool single) {
  Expected<P> e = expectedMember(std::move(key), Kind::kNumber, address);
  e.set = set;
  e.range = range;
  e.integral = integral;
  e.single = single;
  return e;
}

/// An expected number member of `P`, `member` under `key`, within `the_range`.
#define CORRIDOR_NUMBER(P, member, key, the_range)                                       \
  ::corridor::testing::expectedNumber<P>(                                                \
      key, [](const P& p) -> const void* { return &p.member; },                          \
      [](P& p, double v) { p.member = static_cast<decltype(P::member)>(v); }, the_range, \
      std::is_integral_v<decltype(P::member)>, std::is_same_v<decltype(P::member), float>)
/// An expected flag, choice or group member of `P`, `member` under `key`.
#define CORRIDOR_MEMBER(P, member, key, the_kind)       \
  ::corridor::testing::expectedMember<P>(key, the_kind, \
                                         [](const P& p) -> const void* { return &p.member; })

/// One visit of a field list.
struct Visit {
  std::string key;
  Kind kind;
  const void* address;
};

/// A visitor that records every visit, one level deep (a group is one visit), and the keys of
/// the rules.
class FieldRecorder {
 public:
  template <class T>
  void number(std::string_view key, const T& value, nav::Unit, const nav::Bounds&,
              nav::Access = nav::Access::kFile) {
    visits.push_back({std::string(key), Kind::kNumber, &value});
  }
  void flag(std::string_view key, const bool& value, nav::Access = nav::Access::kFile) {
    visits.push_back({std::string(key), Kind::kFlag, &value});
  }
  template <class E, std::size_t N>
  void choice(std::string_view key, const E& value, const nav::Choice<E> (&)[N]) {
    visits.push_back({std::string(key), Kind::kChoice, &value});
  }
  template <class G>
  void group(std::string_view key, const G& part, nav::Access = nav::Access::kFile) {
    visits.push_back({std::string(key), Kind::kGroup, &part});
  }
  template <class T>
  void check(std::string_view key, const T&, bool, std::string_view) {
    rule_keys.emplace_back(key);
  }

  std::vector<Visit> visits;           ///< in list order
  std::vector<std::string> rule_keys;  ///< the key each rule names
};

/// Every member of `P` is visited exactly once, under its expected key, and each rule names a
/// key of the list.
template <class P>
void expectFieldList(const std::vector<Expected<P>>& expected) {
  const P params{};
  FieldRecorder recorder;
  P::fields(params, recorder);
  EXPECT_EQ(recorder.visits.size(), memberCount<P>()) << "a member is missing from the list";
  EXPECT_EQ(recorder.visits.size(), expected.size());
  std::set<std::string> keys;
  std::set<const void*> addresses;
  for (const Visit& v : recorder.visits) {
    EXPECT_TRUE(keys.insert(v.key).second) << "key visited twice: " << v.key;
    EXPECT_TRUE(addresses.insert(v.address).second) << "member visited twice: " << v.key;
  }
  for (const Expected<P>& e : expected) {
    int found = 0;
    for (const Visit& v : recorder.visits) {
      if (v.key != e.key) continue;
      ++found;
      EXPECT_EQ(v.address, e.address(params)) << e.key << " visits another member";
      EXPECT_EQ(v.kind, e.kind) << e.key;
    }
    EXPECT_EQ(found, 1) << e.key;
  }
  for (const std::string& key : recorder.rule_keys) EXPECT_EQ(keys.count(key), 1u) << key;
}

/// validate() of `params` throws std::invalid_argument whose message starts with `prefix`.
template <class P>
void expectRefused(const P& params, const std::string& prefix, const std::string& what) {
  try {
    params.validate();
    ADD_FAILURE() << what << ": accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << what << ": " << e.what();
  }
}

/// validate() of `params` passes.
template <class P>
void expectAccepted(const P& params, const std::string& what) {
  try {
    params.validate();
  } catch (const std::invalid_argument& e) {
    ADD_FAILURE() << what << ": refused: " << e.what();
  }
}

/// The next value after `v` towards `to`, in the member's own steps.
template <class P>
double step(const Expected<P>& e, double v, double to) {
  if (e.integral) return v + (to > v ? 1.0 : -1.0);
  if (e.single) return std::nextafter(static_cast<float>(v), static_cast<float>(to));
  return std::nextafter(v, to);
}

/// Probes one end of a number member: `end` itself (or the next value inside, when open) is
/// accepted, the next value outside refused, naming `root.key`.
template <class P>
void probeEnd(const Expected<P>& e, const std::string& root, bool low) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double end = low ? e.range.lo : e.range.hi;
  const bool open = low ? e.range.lo_open : e.range.hi_open;
  const double outward = low ? -kInf : kInf;
  const std::string prefix = root + "." + e.key + ": ";
  const std::string what = e.key + (low ? " low end " : " high end ") + std::to_string(end);
  if (!(low && e.lo_ruled)) {
    P inside{};
    if (low && e.make_room) e.make_room(inside);
    e.set(inside, open ? step(e, end, -outward) : end);
    expectAccepted(inside, what);
  }
  P outside{};
  e.set(outside, open ? end : step(e, end, outward));
  expectRefused(outside, prefix, what);
}

/// For each number member: validate() accepts the ends of its range and refuses the values just
/// past them, and infinity and NaN; the defaults pass.
template <class P>
void expectBounds(const std::vector<Expected<P>>& expected, const std::string& root) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  expectAccepted(P{}, root + " defaults");
  for (const Expected<P>& e : expected) {
    if (e.kind != Kind::kNumber) continue;
    SCOPED_TRACE(e.key);
    if (std::isfinite(e.range.lo)) probeEnd(e, root, true);
    if (std::isfinite(e.range.hi)) probeEnd(e, root, false);
    if (e.integral) continue;
    for (const double bad : {kInf, -kInf, std::numeric_limits<double>::quiet_NaN()}) {
      P params{};
      e.set(params, bad);
      expectRefused(params, root + "." + e.key + ": ", e.key + " " + std::to_string(bad));
    }
  }
}

}  // namespace corridor::testing
