#include "tools/validate_command.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "sim/spec/spec_error.h"
#include "sim/spec/spec_file.h"
#include "tools/cli_flags.h"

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

Subcommand addValidateCommand(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto* command = app.add_subcommand(
      "validate",
      "Check world, robot and lighting YAML files; one line per bad file, exit 2 if any");
  command->add_option("files", *files, "YAML files to check")->required();
  return {command, [files] { return runValidate(*files, std::cerr); }};
}

}  // namespace corridor::tools
