#include "nav/paper_controller.h"

namespace corridor::nav {

PaperController::PaperController(const NavigatorParams& params)
    : params_(params), navigator_(std::in_place, params) {}

void PaperController::reset(const ControllerInfo& info) {
  info_ = info;
  navigator_.emplace(params_);
}

std::optional<VelocityCommand> PaperController::command(const ControllerFrame& frame) {
  const NavigatorOutput& out =
      frame.depth != nullptr ? navigator_->step(*frame.depth, info_.nominal_mount, frame.odometry)
                             : navigator_->withoutFrame(frame.time_s);
  if (!out.command_sent) return std::nullopt;
  return out.command;
}

}  // namespace corridor::nav
