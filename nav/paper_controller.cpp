#include "nav/paper_controller.h"

namespace corridor::nav {

PaperController::PaperController(const NavigatorParams& params)
    : params_(params), navigator_(std::in_place, params) {}

void PaperController::reset(const ControllerInfo& info) {
  info_ = info;
  // A stack that has seen nothing is already as new: a trial's first reset builds nothing.
  if (used_) navigator_.emplace(params_);
  used_ = false;
}

std::optional<VelocityCommand> PaperController::command(const ControllerFrame& frame) {
  used_ = true;
  const NavigatorOutput& out =
      frame.depth != nullptr ? navigator_->step(*frame.depth, info_.nominal_mount, frame.odometry)
                             : navigator_->withoutFrame(frame.time_s);
  if (!out.command_sent) return std::nullopt;
  return out.command;
}

}  // namespace corridor::nav
