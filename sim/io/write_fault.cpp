#include "sim/io/write_fault.h"

#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

namespace corridor::sim::io {

namespace {

std::invalid_argument badValue(const std::string& value) {
  return std::invalid_argument(std::string(kWriteFaultVariable) + "='" + value +
                               "': expected FILE_NAME or FILE_NAME:N with N a whole number >= 1");
}

// The variable as read once per process; nullopt when unset.
const std::optional<WriteFault>& configuredFault() {
  static const std::optional<WriteFault> fault = []() -> std::optional<WriteFault> {
    const char* value = std::getenv(kWriteFaultVariable);
    if (value == nullptr) return std::nullopt;
    return parseWriteFault(value);
  }();
  return fault;
}

}  // namespace

WriteFault parseWriteFault(const std::string& value) {
  WriteFault fault;
  const auto colon = value.rfind(':');
  fault.file_name = value.substr(0, colon);
  if (colon != std::string::npos) {
    const char* first = value.data() + colon + 1;
    const char* last = value.data() + value.size();
    const auto [end, ec] = std::from_chars(first, last, fault.nth);
    if (ec != std::errc() || end != last || fault.nth < 1) throw badValue(value);
  }
  if (fault.file_name.empty() || fault.file_name.find('/') != std::string::npos)
    throw badValue(value);
  return fault;
}

void checkWriteFaultVariable() { static_cast<void>(configuredFault()); }

bool injectedWriteFault(const std::string& path) {
  const auto& fault = configuredFault();
  if (!fault || std::filesystem::path(path).filename() != fault->file_name) return false;
  static std::mutex mutex;
  static int writes = 0;
  const std::lock_guard<std::mutex> lock(mutex);
  return ++writes == fault->nth;
}

}  // namespace corridor::sim::io
