#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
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

// A plain scalar as YAML 1.2's core schema reads it: null, a boolean, a number or a string.
void appendScalar(const NodeRef& node, std::string& out) {
  const YAML::Node& n = node.node();
  const std::string text = n.Scalar();
  if (n.Tag() != "!") {  // an unquoted scalar
    if (text == "null" || text == "~" || text.empty()) return void(out += "null");
    if (text == "true" || text == "false") return void(out += text);
    try {
      std::size_t used = 0;
      const double value = std::stod(text, &used);
      if (used == text.size() && std::isfinite(value)) return void(out += text);
    } catch (const std::exception&) {  // not a number: a string
    }
  }
  appendJsonString(text, out);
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
