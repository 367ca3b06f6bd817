#include "nav/param_fields.h"

#include <sstream>
#include <stdexcept>
#include <vector>

namespace corridor::nav {

std::string formatValue(double value, bool integral) {
  // Integer fields hold ints, so the cast is exact for every value they can hold.
  if (integral && std::isfinite(value) && std::abs(value) < 1e15) {
    return std::to_string(static_cast<long long>(value));
  }
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string describe(const Bounds& b, Unit unit, bool integral) {
  // The same words and number forms as the YAML loaders' own bounds (sim/yaml_reader.cpp), so
  // that a file's value out of a field's bounds reads like any other value out of range.
  const double scale = heldPerWritten(unit);
  const bool has_min = std::isfinite(b.min);
  const bool has_max = std::isfinite(b.max);
  const std::string min = has_min ? formatValue(b.min / scale, integral) : "";
  const std::string max = has_max ? formatValue(b.max / scale, integral) : "";
  if (has_min && has_max) {
    return std::string("must lie in ") + (b.min_exclusive ? "(" : "[") + min + ", " + max +
           (b.max_exclusive ? ")" : "]");
  }
  if (has_min) return std::string("must be ") + (b.min_exclusive ? "> " : ">= ") + min;
  if (has_max) return std::string("must be ") + (b.max_exclusive ? "< " : "<= ") + max;
  return "must be finite";
}

void ParamChecker::fail(std::string_view key, const std::string& problem) const {
  std::vector<std::string_view> parts{key};
  for (const ParamChecker* at = this; at != nullptr; at = at->parent_) parts.push_back(at->key_);
  std::string path;
  for (auto part = parts.rbegin(); part != parts.rend(); ++part) {
    path += (path.empty() ? "" : ".") + std::string(*part);
  }
  throw std::invalid_argument(path + ": " + problem);
}

}  // namespace corridor::nav
