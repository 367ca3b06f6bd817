#include "sim/spec/yaml_reader.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

namespace corridor::sim::spec::yaml {

std::string formatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

namespace {

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar: {
      std::string text = node.Scalar();
      if (text.size() > 40) text = text.substr(0, 37) + "...";
      return "'" + text + "'";
    }
    case YAML::NodeType::Undefined:
      break;
  }
  return "an undefined value";
}

std::string describeBounds(const Bounds& b) {
  const bool has_min = std::isfinite(b.min);
  const bool has_max = std::isfinite(b.max);
  if (has_min && has_max) {
    return std::string("must lie in ") + (b.min_exclusive ? "(" : "[") + formatNumber(b.min) +
           ", " + formatNumber(b.max) + (b.max_exclusive ? ")" : "]");
  }
  if (has_min)
    return std::string("must be ") + (b.min_exclusive ? "> " : ">= ") + formatNumber(b.min);
  if (has_max)
    return std::string("must be ") + (b.max_exclusive ? "< " : "<= ") + formatNumber(b.max);
  return "must be finite";
}

bool within(double value, const Bounds& b) {
  if (b.min_exclusive ? !(value > b.min) : !(value >= b.min)) return false;
  if (b.max_exclusive ? !(value < b.max) : !(value <= b.max)) return false;
  return true;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string joinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

NodeRef parseText(const std::string& text, std::shared_ptr<const std::string> file) {
  const auto nul = text.find('\0');
  if (nul != std::string::npos) {
    throw SpecError({*file, 1, 1, ""},
                    "not a YAML text file (binary data at byte " + std::to_string(nul) + ")");
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const int line = e.mark.is_null() ? 1 : e.mark.line + 1;
    const int column = e.mark.is_null() ? 1 : e.mark.column + 1;
    throw SpecError({*file, line, column, ""}, "not valid YAML: " + e.msg);
  }
  return NodeRef(std::move(root), std::move(file), "");
}

}  // namespace

NodeRef::NodeRef(YAML::Node node, std::shared_ptr<const std::string> file, std::string key_path)
    : node_(std::move(node)), file_(std::move(file)), key_path_(std::move(key_path)) {}

NodeRef NodeRef::loadFile(const std::filesystem::path& path) {
  auto file = std::make_shared<const std::string>(path.string());
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw SpecError({*file, 1, 1, ""}, "cannot read: is a directory, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw SpecError({*file, 1, 1, ""}, std::string("cannot read: ") + std::strerror(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SpecError({*file, 1, 1, ""}, "cannot read: I/O error");
  return parseText(text.str(), std::move(file));
}

NodeRef NodeRef::loadString(const std::string& text, const std::string& file_name) {
  return parseText(text, std::make_shared<const std::string>(file_name));
}

SpecLocation NodeRef::location() const {
  YAML::Mark mark = fallback_mark_;
  if (node_.IsDefined()) {
    const YAML::Mark own = node_.Mark();
    if (!own.is_null()) mark = own;
  }
  if (mark.is_null()) return {*file_, 1, 1, key_path_};
  return {*file_, mark.line + 1, mark.column + 1, key_path_};
}

void NodeRef::fail(const std::string& problem) const { throw SpecError(location(), problem); }

double NodeRef::asNumber(Bounds bounds) const {
  if (!node_.IsScalar()) fail("expected a number, got " + describe(node_));
  // yaml-cpp tags quoted scalars "!": "1.5" in quotes is text, not a number.
  if (node_.Tag() == "!") fail("expected a number, got the quoted text " + describe(node_));
  double value = 0.0;
  if (!YAML::convert<double>::decode(node_, value)) {
    fail("expected a number, got " + describe(node_));
  }
  if (!std::isfinite(value)) fail("must be a finite number, got " + describe(node_));
  if (!within(value, bounds)) fail(describeBounds(bounds) + ", got " + formatNumber(value));
  return value;
}

int NodeRef::asInteger(int min, int max) const {
  if (!node_.IsScalar() || node_.Tag() == "!") fail("expected an integer, got " + describe(node_));
  long long value = 0;
  if (!YAML::convert<long long>::decode(node_, value)) {
    fail("expected an integer, got " + describe(node_));
  }
  if (value < min || value > max) {
    fail("must lie in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
         std::to_string(value));
  }
  return static_cast<int>(value);
}

std::uint64_t NodeRef::asSeed() const {
  if (!node_.IsScalar() || node_.Tag() == "!") fail("expected a seed, got " + describe(node_));
  const std::string& text = node_.Scalar();
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) {
    fail("must be a whole number from 0 to 2^64 - 1, got " + describe(node_));
  }
  return value;
}

std::string NodeRef::asString() const {
  if (!node_.IsScalar()) fail("expected text, got " + describe(node_));
  return node_.Scalar();
}

bool NodeRef::asBool() const {
  bool value = false;
  if (!node_.IsScalar() || node_.Tag() == "!" || !YAML::convert<bool>::decode(node_, value)) {
    fail("expected true or false, got " + describe(node_));
  }
  return value;
}

std::string NodeRef::asChoice(const std::vector<std::string>& choices) const {
  const std::string value = asString();
  if (std::find(choices.begin(), choices.end(), value) != choices.end()) return value;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail("must be one of " + list + "; got '" + value + "'");
}

std::vector<NodeRef> NodeRef::elements() const {
  if (!node_.IsSequence()) fail("expected a sequence, got " + describe(node_));
  std::vector<NodeRef> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(element(i));
  return out;
}

void NodeRef::requireSequence(std::size_t expected_size) const {
  if (!node_.IsSequence() || node_.size() != expected_size) {
    fail("expected a sequence of " + std::to_string(expected_size) + " numbers, got " +
         (node_.IsSequence() ? std::to_string(node_.size()) + " elements" : describe(node_)));
  }
}

NodeRef NodeRef::element(std::size_t index) const {
  NodeRef child(node_[index], file_, key_path_ + "[" + std::to_string(index) + "]");
  child.fallback_mark_ = node_.Mark();
  return child;
}

MapReader::MapReader(const NodeRef& map) : map_(map) {
  const YAML::Node& node = map.node();
  if (!node.IsMap()) {
    map.fail(node.IsNull() && map.keyPath().empty() ? "the file is empty; expected a mapping"
                                                    : "expected a mapping, got " + describe(node));
  }
  std::map<std::string, int> first_line;
  for (auto it = node.begin(); it != node.end(); ++it) {
    NodeRef key(it->first, map_.file_, map.keyPath());
    if (!it->first.IsScalar()) key.fail("keys must be plain text, got " + describe(it->first));
    const std::string name = it->first.Scalar();
    const SpecLocation at = key.location();
    const auto [pos, inserted] = first_line.emplace(name, at.line);
    if (!inserted) {
      throw SpecError({at.file, at.line, at.column, joinPath(map.keyPath(), name)},
                      "duplicate key (first given on line " + std::to_string(pos->second) + ")");
    }
  }
}

bool MapReader::has(const std::string& key) const { return map_.node()[key].IsDefined(); }

NodeRef MapReader::childRef(const std::string& key) const {
  NodeRef child(map_.node()[key], map_.file_, joinPath(map_.keyPath(), key));
  child.fallback_mark_ = map_.node().Mark();
  return child;
}

NodeRef MapReader::required(const std::string& key) {
  read_keys_.insert(key);
  if (!has(key)) {
    SpecLocation at = map_.location();
    at.key_path = joinPath(map_.keyPath(), key);
    // A near miss among the keys present is most likely a typo of this one: point at it.
    for (auto it = map_.node().begin(); it != map_.node().end(); ++it) {
      const std::string present = it->first.Scalar();
      if (map_.node()[present].IsDefined() && editDistance(present, key) <= 2 && present != key) {
        const YAML::Mark mark = it->first.Mark();
        at.line = mark.line + 1;
        at.column = mark.column + 1;
        throw SpecError(at, "required key is missing (is '" + present + "' a misspelling?)");
      }
    }
    throw SpecError(at, "required key is missing");
  }
  return childRef(key);
}

std::optional<NodeRef> MapReader::optional(const std::string& key) {
  read_keys_.insert(key);
  if (!has(key)) return std::nullopt;
  return childRef(key);
}

double MapReader::number(const std::string& key, Bounds bounds) {
  return required(key).asNumber(bounds);
}

double MapReader::numberOr(const std::string& key, double fallback, Bounds bounds) {
  const auto child = optional(key);
  return child ? child->asNumber(bounds) : fallback;
}

double MapReader::angleDeg(const std::string& key, Bounds bounds_deg) {
  return number(key, bounds_deg) * std::numbers::pi / 180.0;
}

double MapReader::angleDegOr(const std::string& key, double fallback_rad, Bounds bounds_deg) {
  const auto child = optional(key);
  return child ? child->asNumber(bounds_deg) * std::numbers::pi / 180.0 : fallback_rad;
}

std::string MapReader::string(const std::string& key) { return required(key).asString(); }

std::string MapReader::stringOr(const std::string& key, const std::string& fallback) {
  const auto child = optional(key);
  return child ? child->asString() : fallback;
}

std::string MapReader::choice(const std::string& key, const std::vector<std::string>& choices) {
  return required(key).asChoice(choices);
}

std::string MapReader::choiceOr(const std::string& key, const std::vector<std::string>& choices,
                                const std::string& fallback) {
  const auto child = optional(key);
  return child ? child->asChoice(choices) : fallback;
}

bool MapReader::boolOr(const std::string& key, bool fallback) {
  const auto child = optional(key);
  return child ? child->asBool() : fallback;
}

void MapReader::rejectUnknownKeys() const {
  for (auto it = map_.node().begin(); it != map_.node().end(); ++it) {
    const std::string name = it->first.Scalar();
    if (read_keys_.count(name) != 0) continue;
    std::string suggestion;
    std::size_t best = 3;  // suggest only near misses
    for (const auto& known : read_keys_) {
      const std::size_t d = editDistance(name, known);
      if (d < best) {
        best = d;
        suggestion = known;
      }
    }
    NodeRef key(it->first, map_.file_, joinPath(map_.keyPath(), name));
    key.fail("unknown key" +
             (suggestion.empty() ? std::string() : " (did you mean '" + suggestion + "'?)"));
  }
}

}  // namespace corridor::sim::spec::yaml
