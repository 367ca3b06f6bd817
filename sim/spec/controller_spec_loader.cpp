#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include "sim/spec/controller_spec.h"
#include "sim/spec/spec_fragments.h"
#include "sim/spec/yaml_reader.h"

namespace corridor::sim::spec {

namespace {

using yaml::MapReader;
using yaml::NodeRef;

void appendJsonString(const std::string& text, std::string& out) {
  out += '"';
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (byte < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", byte);
      out += escaped;
    } else {
      out += ch;
    }
  }
  out += '"';
}

// A number in JSON's shortest form that reads back as the same double.
std::string jsonNumber(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  return std::string(text, end);
}

// A plain scalar as YAML 1.2's core schema reads it, written as JSON: null, a boolean, an
// integer, a float or, failing all of those, a string. A quoted scalar is always a string.
void appendScalar(const NodeRef& node, std::string& out) {
  static const std::regex kNull("null|Null|NULL|~|");
  static const std::regex kBool("true|True|TRUE|false|False|FALSE");
  static const std::regex kYesNo("yes|Yes|YES|no|No|NO|on|On|ON|off|Off|OFF|y|Y|n|N");
  static const std::regex kInteger("[-+]?[0-9]+");
  static const std::regex kOctal("0o[0-7]+");
  static const std::regex kHex("0x[0-9a-fA-F]+");
  static const std::regex kFloat("[-+]?(\\.[0-9]+|[0-9]+(\\.[0-9]*)?)([eE][-+]?[0-9]+)?");
  static const std::regex kSpecial("[-+]?\\.(inf|Inf|INF)|\\.(nan|NaN|NAN)");
  const std::string text = node.node().Scalar();
  if (node.node().Tag() == "!") return appendJsonString(text, out);  // quoted
  if (std::regex_match(text, kNull)) return void(out += "null");
  if (std::regex_match(text, kBool))
    return void(out += text[0] == 't' || text[0] == 'T' ? "true" : "false");
  if (std::regex_match(text, kYesNo)) {
    node.fail("write true or false, or quote it for a string (a parameter's '" + text +
              "' would be a string, not a boolean)");
  }
  if (std::regex_match(text, kSpecial))
    node.fail("a parameter must be finite (JSON has no " + text + ")");
  double value = 0.0;
  const bool octal = std::regex_match(text, kOctal);
  if (octal || std::regex_match(text, kHex)) {
    errno = 0;
    value = static_cast<double>(std::strtoull(text.c_str() + 2, nullptr, octal ? 8 : 16));
    if (errno == ERANGE) node.fail("a parameter must fit in 64 bits, got " + text);
  } else if (std::regex_match(text, kInteger) || std::regex_match(text, kFloat)) {
    value = std::strtod(text.c_str(), nullptr);
  } else {
    return appendJsonString(text, out);
  }
  if (!std::isfinite(value)) node.fail("a parameter must be finite, got " + text);
  out += jsonNumber(value);
}

// The parameters as JSON, which both a Python and a C++ controller can read.
void appendJson(const NodeRef& node, std::string& out) {
  const YAML::Node& n = node.node();
  if (n.IsMap()) {
    MapReader map(node);  // rejects duplicate keys
    out += '{';
    bool first = true;
    for (const auto& entry : n) {
      if (!first) out += ',';
      first = false;
      const std::string key = entry.first.as<std::string>();
      appendJsonString(key, out);
      out += ':';
      appendJson(map.required(key), out);
    }
    out += '}';
  } else if (n.IsSequence()) {
    out += '[';
    bool first = true;
    for (const NodeRef& element : node.elements()) {
      if (!first) out += ',';
      first = false;
      appendJson(element, out);
    }
    out += ']';
  } else if (n.IsScalar()) {
    appendScalar(node, out);
  } else {
    out += "null";
  }
}

bool isIdentifier(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  for (const char ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_') return false;
  }
  return true;
}

void readControllerMapping(const NodeRef& node, ControllerSpec& c) {
  MapReader map(node);
  const auto python = map.optional("python");
  const auto cpp = map.optional("cpp");
  if (python.has_value() == cpp.has_value()) {
    node.fail("give one of 'python: FILE.py' (with 'class') or 'cpp: NAME', or write 'paper'");
  }
  if (python) {
    c.kind = ControllerSpec::Kind::kPython;
    if (std::filesystem::path(python->asString()).extension() != ".py") {
      python->fail("expected a Python file ending in .py");
    }
    c.python_file = std::filesystem::absolute(namedFile(*python)).lexically_normal().string();
    const NodeRef name = map.required("class");
    c.class_name = name.asString();
    if (!isIdentifier(c.class_name)) name.fail("expected a Python class name");
  } else {
    c.kind = ControllerSpec::Kind::kCpp;
    c.class_name = cpp->asString();
    if (!isIdentifier(c.class_name)) cpp->fail("expected a name (letters, digits, _)");
  }
  if (auto params = map.optional("params")) {
    if (!params->node().IsMap()) params->fail("expected a mapping of parameters");
    c.params_json.clear();
    appendJson(*params, c.params_json);
  }
  c.budget_s = map.numberOr("budget_s", c.budget_s, {0.0, 3600.0});
  map.rejectUnknownKeys();
}

}  // namespace

void readController(const NodeRef& node, ControllerSpec& controller) {
  ControllerSpec c;
  const SpecLocation at = node.location();
  c.where = at.file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": " +
            at.key_path;
  if (node.node().IsScalar()) {
    if (node.asString() != "paper") {
      node.fail("expected 'paper' or a mapping {python: FILE.py, class: NAME} or {cpp: NAME}");
    }
  } else {
    readControllerMapping(node, c);
  }
  controller = std::move(c);
}

std::string ControllerSpec::label() const {
  switch (kind) {
    case Kind::kPaper:
      return "paper";
    case Kind::kPython:
      return "python:" + std::filesystem::path(python_file).filename().string() + ":" + class_name;
    case Kind::kCpp:
      return "cpp:" + class_name;
  }
  return "invalid";
}

}  // namespace corridor::sim::spec
