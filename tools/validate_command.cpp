#include "tools/validate_command.h"

#include "sim/spec/spec_error.h"
#include "sim/spec/spec_file.h"

namespace corridor::tools {

int runValidate(const std::vector<std::string>& files, std::ostream& errors) {
  int status = 0;
  for (const auto& file : files) {
    try {
      (void)sim::spec::validateSpecFile(file);
    } catch (const sim::spec::SpecError& e) {
      errors << e.what() << '\n';
      status = 2;
    }
  }
  return status;
}

}  // namespace corridor::tools
