#include "python/python_controller.h"

#include <pybind11/eval.h>
#include <pybind11/numpy.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "sim/experiment/first_line.h"

namespace corridor::python {

namespace py = pybind11;

namespace {

py::object simpleNamespace(const py::dict& fields) {
  return py::module_::import("types").attr("SimpleNamespace")(**fields);
}

// What a Python error says in one line: "TypeError: bad operand".
std::string pythonError(const py::error_already_set& e) {
  return sim::experiment::firstLine(e.what());
}

// A Python error from a controller as the trial takes it: an Exception is the controller's
// failure; KeyboardInterrupt or SystemExit (no Exception) asks to stop everything.
[[noreturn]] void throwControllerFailure(const py::error_already_set& e) {
  if (e.matches(PyExc_Exception)) throw nav::ControllerError(pythonError(e));
  throw nav::ControllerAbort(pythonError(e));
}

std::string typeName(const py::handle& object) {
  return py::str(py::type::handle_of(object).attr("__name__"));
}

double numberAttr(const py::handle& object, const char* name) {
  if (!py::hasattr(object, name)) throw std::invalid_argument(std::string("no attribute ") + name);
  return object.attr(name).cast<double>();
}

// Imports a controller's file once per process and makes its class with the parameters. Kept
// in sys.modules, so that a forked worker has it already.
constexpr const char* kLoaderName = "corridor_sim_loader";
constexpr const char* kLoaderCode = R"(
import importlib.util, json, os, sys

_loaded = {}

def load_module(path):
    module = _loaded.get(path)
    if module is None:
        folder = os.path.dirname(path)
        if folder not in sys.path:
            sys.path.insert(0, folder)
        name = "corridor_sim_user_" + os.path.splitext(os.path.basename(path))[0]
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        try:
            spec.loader.exec_module(module)
        except BaseException:
            del sys.modules[name]
            raise
        _loaded[path] = module
    return module

def make_controller(path, class_name, params_json):
    cls = getattr(load_module(path), class_name, None)
    if not isinstance(cls, type):
        raise LookupError(os.path.basename(path) + " has no class " + class_name)
    return cls(**json.loads(params_json))
)";

py::object loaderModule() {
  const py::dict modules = py::module_::import("sys").attr("modules");
  if (modules.contains(kLoaderName)) return modules[kLoaderName];
  py::object module = py::module_::import("types").attr("ModuleType")(kLoaderName);
  py::exec(kLoaderCode, module.attr("__dict__"));
  modules[kLoaderName] = module;
  return module;
}

// See pythonController(). Hidden, as the pybind11 types it holds.
class PythonController final : public nav::Controller {
 public:
  explicit PythonController(py::object instance);
  ~PythonController() override;
  PythonController(const PythonController&) = delete;
  PythonController& operator=(const PythonController&) = delete;

  void reset(const nav::ControllerInfo& info) override;
  std::optional<nav::VelocityCommand> command(const nav::ControllerFrame& frame) override;

 private:
  py::object instance_;
};

}  // namespace

PythonController::PythonController(py::object instance) : instance_(std::move(instance)) {
  // numpy's import is the frames' to pay, not the first command's budget.
  (void)py::module_::import("numpy");
  for (const char* method : {"reset", "command"}) {
    if (!py::hasattr(instance_, method) || !PyCallable_Check(instance_.attr(method).ptr())) {
      throw std::invalid_argument(typeName(instance_) + " has no method " + method + "()");
    }
  }
}

PythonController::~PythonController() {
  const py::gil_scoped_acquire gil;
  instance_ = py::object();
}

void PythonController::reset(const nav::ControllerInfo& info) {
  const py::gil_scoped_acquire gil;
  try {
    instance_.attr("reset")(infoObject(info));
  } catch (const py::error_already_set& e) {
    throwControllerFailure(e);
  }
}

std::optional<nav::VelocityCommand> PythonController::command(const nav::ControllerFrame& frame) {
  const py::gil_scoped_acquire gil;
  try {
    return commandFromObject(instance_.attr("command")(frameObject(frame)));
  } catch (const py::error_already_set& e) {
    throwControllerFailure(e);
  }
}

std::unique_ptr<nav::Controller> pythonController(py::object instance) {
  return std::make_unique<PythonController>(std::move(instance));
}

py::object frameObject(const nav::ControllerFrame& frame) {
  py::dict fields;
  if (frame.depth != nullptr) {
    const nav::CameraIntrinsics& k = frame.depth->intrinsics;
    py::array_t<float> depth({k.height, k.width});
    std::memcpy(depth.mutable_data(), frame.depth->depth_m.data(),
                frame.depth->depth_m.size() * sizeof(float));
    fields["depth"] = depth;
    fields["stamp_s"] = frame.depth->stamp_s;
  } else {
    fields["depth"] = py::none();
    fields["stamp_s"] = py::none();
  }
  fields["delivered"] = frame.depth != nullptr;
  fields["odometry"] =
      py::make_tuple(frame.odometry.x_m, frame.odometry.y_m, frame.odometry.yaw_rad);
  fields["time_s"] = frame.time_s;
  return simpleNamespace(fields);
}

py::object infoObject(const nav::ControllerInfo& info) {
  const nav::CameraIntrinsics& k = info.intrinsics;
  const nav::CameraMount& m = info.nominal_mount;
  py::dict intrinsics, mount, fields;
  intrinsics["width"] = k.width;
  intrinsics["height"] = k.height;
  intrinsics["fx_px"] = k.fx_px;
  intrinsics["fy_px"] = k.fy_px;
  intrinsics["cx_px"] = k.cx_px;
  intrinsics["cy_px"] = k.cy_px;
  mount["height_m"] = m.height_m;
  mount["pitch_down_rad"] = m.pitch_down_rad;
  mount["forward_m"] = m.forward_m;
  mount["lateral_m"] = m.lateral_m;
  fields["intrinsics"] = simpleNamespace(intrinsics);
  fields["mount"] = simpleNamespace(mount);
  fields["frame_rate_hz"] = info.frame_rate_hz;
  fields["corridor_width_m"] = info.corridor_width_m;
  fields["follow_side"] = info.follow_side == nav::WallSide::kRight ? "right" : "left";
  fields["max_linear_mps"] = info.max_linear_mps;
  fields["max_angular_radps"] = info.max_angular_radps;
  fields["seed"] = info.seed;
  return simpleNamespace(fields);
}

nav::ControllerInfo infoFromObject(const py::handle& info) {
  nav::ControllerInfo out;
  const py::object k = info.attr("intrinsics");
  const py::object m = info.attr("mount");
  out.intrinsics.width = k.attr("width").cast<int>();
  out.intrinsics.height = k.attr("height").cast<int>();
  out.intrinsics.fx_px = numberAttr(k, "fx_px");
  out.intrinsics.fy_px = numberAttr(k, "fy_px");
  out.intrinsics.cx_px = numberAttr(k, "cx_px");
  out.intrinsics.cy_px = numberAttr(k, "cy_px");
  out.nominal_mount.height_m = numberAttr(m, "height_m");
  out.nominal_mount.pitch_down_rad = numberAttr(m, "pitch_down_rad");
  out.nominal_mount.forward_m = numberAttr(m, "forward_m");
  out.nominal_mount.lateral_m = numberAttr(m, "lateral_m");
  out.frame_rate_hz = numberAttr(info, "frame_rate_hz");
  out.corridor_width_m = numberAttr(info, "corridor_width_m");
  out.follow_side = info.attr("follow_side").cast<std::string>() == "left" ? nav::WallSide::kLeft
                                                                           : nav::WallSide::kRight;
  out.max_linear_mps = numberAttr(info, "max_linear_mps");
  out.max_angular_radps = numberAttr(info, "max_angular_radps");
  out.seed = info.attr("seed").cast<std::uint64_t>();
  return out;
}

nav::DepthFrame depthFrameFromObject(const py::handle& frame,
                                     const nav::CameraIntrinsics& intrinsics) {
  const auto depth =
      py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(frame.attr("depth"));
  if (!depth || depth.ndim() != 2 || depth.shape(0) != intrinsics.height ||
      depth.shape(1) != intrinsics.width) {
    throw std::invalid_argument("frame.depth: expected a " + std::to_string(intrinsics.height) +
                                " x " + std::to_string(intrinsics.width) + " array");
  }
  nav::DepthFrame out;
  out.intrinsics = intrinsics;
  out.stamp_s = numberAttr(frame, "stamp_s");
  out.depth_m.assign(depth.data(), depth.data() + depth.size());
  return out;
}

std::optional<nav::VelocityCommand> commandFromObject(const py::handle& result) {
  if (result.is_none()) return std::nullopt;
  const auto wrong = [&] {
    return nav::ControllerError("command() returned " + typeName(result) +
                                "; expected (v_mps, w_radps) or None");
  };
  if (!py::isinstance<py::sequence>(result) || py::isinstance<py::str>(result)) throw wrong();
  const auto pair = py::reinterpret_borrow<py::sequence>(result);
  if (pair.size() != 2) throw wrong();
  nav::VelocityCommand command;
  try {
    command.linear_mps = pair[0].cast<double>();
    command.angular_radps = pair[1].cast<double>();
  } catch (const py::cast_error&) {
    throw wrong();
  }
  return command;
}

std::unique_ptr<nav::Controller> makePythonController(const sim::spec::ScenarioSpec& scenario) {
  const sim::spec::ControllerSpec& spec = scenario.controller;
  const py::gil_scoped_acquire gil;
  try {
    const py::object instance =
        loaderModule().attr("make_controller")(spec.python_file, spec.class_name, spec.params_json);
    return std::make_unique<PythonController>(instance);
  } catch (const py::error_already_set& e) {
    throw std::runtime_error(pythonError(e));
  }
}

}  // namespace corridor::python
