#pragma once
// Internal to corridor_sim: strict reading of user YAML with locations in every error. Only the
// sim/*.cpp loaders include this header, so yaml-cpp stays out of every public interface.

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "sim/spec/spec_error.h"

namespace corridor::sim::spec::yaml {

/// A number as messages show it: the shortest of fixed and scientific forms ("0.75", "1e-06").
[[nodiscard]] std::string formatNumber(double value);

/// Allowed interval for a number; the message names the rule when a value falls outside.
struct Bounds {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
};

inline constexpr Bounds kAnyFinite{};
inline constexpr Bounds kPositive{0.0, std::numeric_limits<double>::infinity(), true, false};
inline constexpr Bounds kNonNegative{0.0, std::numeric_limits<double>::infinity(), false, false};

/// A YAML node with the file it came from and its dotted key path.
class NodeRef {
 public:
  NodeRef(YAML::Node node, std::shared_ptr<const std::string> file, std::string key_path);

  /// Reads and parses a whole file; an unreadable file or broken YAML becomes a SpecError.
  static NodeRef loadFile(const std::filesystem::path& path);
  /// Parses text as if it were the file `file_name` (for tests and for embedded defaults).
  static NodeRef loadString(const std::string& text, const std::string& file_name);

  [[nodiscard]] const YAML::Node& node() const { return node_; }
  [[nodiscard]] const std::string& keyPath() const { return key_path_; }
  [[nodiscard]] const std::string& file() const { return *file_; }
  /// The location of this node (or of the nearest enclosing node yaml-cpp gave a mark to).
  [[nodiscard]] SpecLocation location() const;
  /// Throws a SpecError located at this node.
  [[noreturn]] void fail(const std::string& problem) const;

  [[nodiscard]] double asNumber(Bounds bounds = kAnyFinite) const;
  [[nodiscard]] int asInteger(int min, int max) const;
  /// A seed: a whole number from 0 to 2^64 - 1, the range `--seed` and a study's trial seeds take.
  [[nodiscard]] std::uint64_t asSeed() const;
  [[nodiscard]] std::string asString() const;
  [[nodiscard]] bool asBool() const;
  /// A string that must be one of `choices`.
  [[nodiscard]] std::string asChoice(const std::vector<std::string>& choices) const;
  /// A sequence of exactly N numbers, each within `bounds`.
  template <std::size_t N>
  [[nodiscard]] std::array<double, N> asNumbers(Bounds bounds = kAnyFinite) const {
    requireSequence(N);
    std::array<double, N> values{};
    for (std::size_t i = 0; i < N; ++i) values[i] = element(i).asNumber(bounds);
    return values;
  }
  /// Elements of a sequence (any length).
  [[nodiscard]] std::vector<NodeRef> elements() const;

 private:
  void requireSequence(std::size_t expected_size) const;
  [[nodiscard]] NodeRef element(std::size_t index) const;

  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string key_path_;
  YAML::Mark fallback_mark_;
  friend class MapReader;
};

/// Reads a mapping key by key, then rejects any key nobody asked for (with a suggestion).
class MapReader {
 public:
  /// Fails unless `map` is a mapping; also rejects duplicate keys.
  explicit MapReader(const NodeRef& map);

  [[nodiscard]] bool has(const std::string& key) const;
  /// The child node; fails when the key is missing.
  [[nodiscard]] NodeRef required(const std::string& key);
  /// The child node, or nothing when the key is absent.
  [[nodiscard]] std::optional<NodeRef> optional(const std::string& key);

  [[nodiscard]] double number(const std::string& key, Bounds bounds = kAnyFinite);
  [[nodiscard]] double numberOr(const std::string& key, double fallback,
                                Bounds bounds = kAnyFinite);
  /// A number written in degrees (the key must end in `_deg`), returned in radians.
  [[nodiscard]] double angleDeg(const std::string& key, Bounds bounds_deg = kAnyFinite);
  [[nodiscard]] double angleDegOr(const std::string& key, double fallback_rad,
                                  Bounds bounds_deg = kAnyFinite);
  [[nodiscard]] std::string string(const std::string& key);
  [[nodiscard]] std::string stringOr(const std::string& key, const std::string& fallback);
  [[nodiscard]] std::string choice(const std::string& key, const std::vector<std::string>& choices);
  [[nodiscard]] std::string choiceOr(const std::string& key,
                                     const std::vector<std::string>& choices,
                                     const std::string& fallback);
  [[nodiscard]] bool boolOr(const std::string& key, bool fallback);

  /// Fails on the first key that was never read.
  void rejectUnknownKeys() const;

  [[nodiscard]] const NodeRef& self() const { return map_; }

 private:
  [[nodiscard]] NodeRef childRef(const std::string& key) const;

  NodeRef map_;
  std::set<std::string> read_keys_;
};

}  // namespace corridor::sim::spec::yaml
