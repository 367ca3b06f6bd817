#pragma once
// A controller written in Python behind nav::Controller, for corridor-sim (which embeds an
// interpreter) and for the module corridor_sim (which lives in one). Every call takes the GIL.

#include <pybind11/pybind11.h>

#include <memory>
#include <optional>

#include "nav/controller.h"
#include "sim/spec/scenario_spec.h"

namespace corridor::python {

/// The frame a Python controller's command() gets: a types.SimpleNamespace with `depth` (a
/// float32 numpy array of height x width metres, NaN where the Kinect gave none, a copy that
/// shares nothing with the simulator; None in a slot without a frame), `delivered`, `stamp_s`
/// (the frame's capture time), `odometry` (x_m, y_m, yaw_rad) and `time_s`. The GIL is held.
[[nodiscard]] pybind11::object frameObject(const nav::ControllerFrame& frame);

/// What reset() gets: a SimpleNamespace with `intrinsics` (width, height, fx_px, fy_px, cx_px,
/// cy_px), `mount` (height_m, pitch_down_rad, forward_m, lateral_m), `frame_rate_hz`,
/// `corridor_width_m`, `follow_side` ("right" or "left"), `max_linear_mps`,
/// `max_angular_radps` and `seed`. The GIL is held.
[[nodiscard]] pybind11::object infoObject(const nav::ControllerInfo& info);

/// The nav types back from those objects (for the paper's stack driven from Python). Throw
/// std::invalid_argument naming what is missing or of the wrong shape.
[[nodiscard]] nav::ControllerInfo infoFromObject(const pybind11::handle& info);
[[nodiscard]] nav::DepthFrame depthFrameFromObject(const pybind11::handle& frame,
                                                   const nav::CameraIntrinsics& intrinsics);

/// What command() returned as a command: None is "send nothing", a pair of real numbers is
/// (v m/s, w rad/s). Throws nav::ControllerError for anything else.
[[nodiscard]] std::optional<nav::VelocityCommand> commandFromObject(const pybind11::handle& result);

/// A Python object with reset(info) and command(frame) as a controller (taking a reference; the
/// GIL must be held). A Python exception in either ends the trial (controller_error) with its
/// first line, `TypeError: ...`. Throws std::invalid_argument when it has no callable reset or
/// command.
[[nodiscard]] std::unique_ptr<nav::Controller> pythonController(pybind11::object instance);

/// Makes the controller of a scenario naming `{python: FILE.py, class: NAME, params}`: imports
/// the file (once per process, its folder first on sys.path), finds the class and calls it with
/// the parameters as keyword arguments. Takes the GIL. Throws std::runtime_error with the
/// Python error's first line (a SyntaxError, a missing class, a TypeError for parameters).
[[nodiscard]] std::unique_ptr<nav::Controller> makePythonController(
    const sim::spec::ScenarioSpec& scenario);

}  // namespace corridor::python
