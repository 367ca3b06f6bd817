#include "nav/perception_params.h"

namespace corridor::nav {

void PerceptionParams::validate() const { checkFields(*this, "PerceptionParams"); }

}  // namespace corridor::nav
