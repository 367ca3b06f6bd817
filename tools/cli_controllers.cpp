#include "tools/cli_controllers.h"

#include "python/embedded_interpreter.h"

namespace corridor::tools {

const sim::experiment::ControllerCatalogue& cliControllers() {
  static const sim::experiment::ControllerCatalogue catalogue = python::embeddedCatalogue();
  return catalogue;
}

sim::experiment::ForkHooks cliForkHooks() { return python::embeddedForkHooks(); }

}  // namespace corridor::tools
