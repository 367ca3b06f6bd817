#pragma once

#include <optional>

#include "nav/controller.h"
#include "nav/navigator.h"

namespace corridor::nav {

/// The paper's navigation stack behind the Controller seam: each frame goes to Navigator::step
/// at the nominal mount, each slot without one to Navigator::withoutFrame, and the frame-loss
/// policy decides whether that slot sends anything.
class PaperController final : public Controller {
 public:
  /// Throws std::invalid_argument when `params` is invalid.
  explicit PaperController(const NavigatorParams& params);

  /// Builds the stack afresh, so that a reset controller acts as a new one would.
  void reset(const ControllerInfo& info) override;
  /// Navigator::step or Navigator::withoutFrame; std::nullopt when the latter sends nothing.
  std::optional<VelocityCommand> command(const ControllerFrame& frame) override;

  /// The stack, for its perception's last result and its output (grids, lines, ND) in views,
  /// bags and the failure-cause evidence.
  [[nodiscard]] const Navigator& navigator() const { return *navigator_; }
  /// What the last reset() was told (the frames' intrinsics, the mount).
  [[nodiscard]] const ControllerInfo& info() const { return info_; }

 private:
  NavigatorParams params_;
  ControllerInfo info_;
  std::optional<Navigator> navigator_;
  bool used_ = false;  // command() was called since the stack was built
};

}  // namespace corridor::nav
