#include "tools/cli_controllers.h"

namespace corridor::tools {

const sim::experiment::ControllerCatalogue& cliControllers() {
  static const sim::experiment::ControllerCatalogue catalogue;
  return catalogue;
}

}  // namespace corridor::tools
