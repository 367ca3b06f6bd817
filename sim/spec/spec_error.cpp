#include "sim/spec/spec_error.h"

#include <cstdio>

namespace corridor::sim::spec {

namespace {

// Control characters from the user's file (a carriage return inside a value, a newline in a quoted
// key or name) are written as escapes, so that the message stays the one line it promises to be.
std::string escapeControls(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (byte < 0x20 || byte == 0x7f) {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", byte);
      out += hex;
    } else {
      out += c;
    }
  }
  return out;
}

std::string formatMessage(const SpecLocation& where, const std::string& problem) {
  const std::string path = where.key_path.empty() ? std::string("(root)") : where.key_path;
  return escapeControls(where.file + ":" + std::to_string(where.line) + ":" +
                        std::to_string(where.column) + ": " + path + ": " + problem);
}

}  // namespace

SpecError::SpecError(SpecLocation where, const std::string& problem)
    : std::runtime_error(formatMessage(where, problem)),
      where_(std::move(where)),
      problem_(problem) {}

}  // namespace corridor::sim::spec
