#include "sim/experiment/trial_record_json.h"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

#include "sim/io/read_file.h"

namespace corridor::sim::experiment {
namespace {

using Json = nlohmann::ordered_json;

// The keys in the order they are written; reading checks against the same list.
constexpr const char* kKeys[] = {"condition",
                                 "trial",
                                 "seed",
                                 "world",
                                 "outcome",
                                 "collision_body",
                                 "cause",
                                 "time_s",
                                 "path_length_m",
                                 "min_clearance_m",
                                 "rms_reference_error_m",
                                 "frames",
                                 "frames_stalled",
                                 "stalls",
                                 "longest_stall_s",
                                 "frames_no_floor",
                                 "frames_one_wall",
                                 "frames_no_walls",
                                 "mean_dropout_fraction",
                                 "sun_exposure",
                                 "trajectory"};

// Written after collision_body, and only when not empty.
constexpr const char* kControllerErrorKey = "controller_error";

// JSON has no NaN or infinity, and nlohmann would write null for both; a failed trial may well
// carry one (a NaN pose ends it), so keep them distinguishable as strings.
Json number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

double toDouble(const Json& j, const std::string& what) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const auto& s = j.get_ref<const std::string&>();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
  }
  throw std::runtime_error(what + ": expected a number, got " + j.dump());
}

int toInt(const Json& j, const std::string& what) {
  if (j.is_number_unsigned()) {
    const auto v = j.get<std::uint64_t>();
    if (v <= static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
      return static_cast<int>(v);
    }
  } else if (j.is_number_integer()) {
    const auto v = j.get<std::int64_t>();
    if (v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max()) {
      return static_cast<int>(v);
    }
  }
  throw std::runtime_error(what + ": expected an integer in the range of int, got " + j.dump());
}

std::string toString(const Json& j, const std::string& what) {
  if (!j.is_string()) throw std::runtime_error(what + ": expected a string, got " + j.dump());
  return j.get<std::string>();
}

TrialOutcome toOutcome(const Json& j) {
  const std::string text = toString(j, "outcome");
  if (const auto outcome = parseTrialOutcome(text)) return *outcome;
  // A typo or a newer simulator's outcome: say which names this build knows.
  std::string known;
  for (const TrialOutcome o : kTrialOutcomes)
    known += (known.empty() ? "" : ", ") + std::string(name(o));
  throw std::runtime_error("outcome: unknown outcome " + Json(text).dump() + " (known: " + known +
                           ")");
}

FailureCause toCause(const Json& j) {
  const std::string text = toString(j, "cause");
  if (const auto cause = parseFailureCause(text)) return *cause;
  std::string known;
  for (const FailureCause c : kFailureCauses)
    known += (known.empty() ? "" : ", ") + std::string(name(c));
  throw std::runtime_error("cause: unknown cause " + Json(text).dump() + " (known: \"\", " + known +
                           ")");
}

}  // namespace

std::string toJsonLine(const TrialRecord& r) {
  Json j;
  j["condition"] = r.condition;
  j["trial"] = r.trial;
  j["seed"] = r.seed;
  j["world"] = r.world;
  j["outcome"] = name(r.outcome);
  j["collision_body"] = r.collision_body;
  // Only a failed controller has one: every other record keeps the bytes it always had.
  if (!r.controller_error.empty()) j["controller_error"] = r.controller_error;
  j["cause"] = name(r.cause);
  j["time_s"] = number(r.time_s);
  j["path_length_m"] = number(r.path_length_m);
  j["min_clearance_m"] = number(r.min_clearance_m);
  j["rms_reference_error_m"] = number(r.rms_reference_error_m);
  j["frames"] = r.frames;
  j["frames_stalled"] = r.frames_stalled;
  j["stalls"] = r.stalls;
  j["longest_stall_s"] = number(r.longest_stall_s);
  j["frames_no_floor"] = r.frames_no_floor;
  j["frames_one_wall"] = r.frames_one_wall;
  j["frames_no_walls"] = r.frames_no_walls;
  j["mean_dropout_fraction"] = number(r.mean_dropout_fraction);
  j["sun_exposure"] = number(r.sun_exposure);
  Json trajectory = Json::array();
  for (const auto& s : r.trajectory) {
    trajectory.push_back({number(s.t_s), number(s.x_m), number(s.y_m), number(s.yaw_rad)});
  }
  j["trajectory"] = std::move(trajectory);
  // nlohmann writes the shortest decimal that reads back as the same double (Grisu2), and
  // escapes nothing it need not; strict error handling rejects strings that are not UTF-8.
  try {
    return j.dump(-1, ' ', false, Json::error_handler_t::strict);
  } catch (const Json::type_error& e) {
    throw std::runtime_error("trial " + std::to_string(r.trial) +
                             ": a string field is not valid UTF-8: " + e.what());
  }
}

TrialRecord trialRecordFromJson(const std::string& line) {
  Json j;
  try {
    j = Json::parse(line);
  } catch (const Json::exception& e) {  // parse_error, and out_of_range for a number like 1e999
    throw std::runtime_error(std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw std::runtime_error("expected a JSON object, got " + j.dump());
  for (const auto& [key, value] : j.items()) {
    bool known = key == kControllerErrorKey;
    for (const char* k : kKeys) known = known || key == k;
    if (!known) throw std::runtime_error("unknown key \"" + key + "\"");
  }
  for (const char* k : kKeys) {
    if (!j.contains(k)) throw std::runtime_error(std::string("missing key \"") + k + "\"");
  }

  TrialRecord r;
  r.condition = toString(j.at("condition"), "condition");
  r.trial = toInt(j.at("trial"), "trial");
  if (!j.at("seed").is_number_unsigned()) {
    throw std::runtime_error("seed: expected a non-negative 64-bit integer, got " +
                             j.at("seed").dump());
  }
  r.seed = j.at("seed").get<std::uint64_t>();
  r.world = toString(j.at("world"), "world");
  r.outcome = toOutcome(j.at("outcome"));
  r.collision_body = toString(j.at("collision_body"), "collision_body");
  if (j.contains(kControllerErrorKey)) {
    r.controller_error = toString(j.at(kControllerErrorKey), kControllerErrorKey);
  }
  r.cause = toCause(j.at("cause"));
  r.time_s = toDouble(j.at("time_s"), "time_s");
  r.path_length_m = toDouble(j.at("path_length_m"), "path_length_m");
  r.min_clearance_m = toDouble(j.at("min_clearance_m"), "min_clearance_m");
  r.rms_reference_error_m = toDouble(j.at("rms_reference_error_m"), "rms_reference_error_m");
  r.frames = toInt(j.at("frames"), "frames");
  r.frames_stalled = toInt(j.at("frames_stalled"), "frames_stalled");
  r.stalls = toInt(j.at("stalls"), "stalls");
  r.longest_stall_s = toDouble(j.at("longest_stall_s"), "longest_stall_s");
  r.frames_no_floor = toInt(j.at("frames_no_floor"), "frames_no_floor");
  r.frames_one_wall = toInt(j.at("frames_one_wall"), "frames_one_wall");
  r.frames_no_walls = toInt(j.at("frames_no_walls"), "frames_no_walls");
  r.mean_dropout_fraction = toDouble(j.at("mean_dropout_fraction"), "mean_dropout_fraction");
  r.sun_exposure = toDouble(j.at("sun_exposure"), "sun_exposure");
  const Json& trajectory = j.at("trajectory");
  if (!trajectory.is_array()) {
    throw std::runtime_error("trajectory: expected an array, got " + trajectory.dump());
  }
  r.trajectory.reserve(trajectory.size());
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const std::string where = "trajectory[" + std::to_string(i) + "]";
    const Json& s = trajectory[i];
    if (!s.is_array() || s.size() != 4) {
      throw std::runtime_error(where + ": expected [t_s, x_m, y_m, yaw_rad], got " + s.dump());
    }
    r.trajectory.push_back({toDouble(s[0], where + "[0]"), toDouble(s[1], where + "[1]"),
                            toDouble(s[2], where + "[2]"), toDouble(s[3], where + "[3]")});
  }
  return r;
}

namespace {

std::vector<TrialRecord> readTrialLines(const std::string& path, bool* dropped_truncated_line) {
  const std::string contents = io::readFile(path);

  std::vector<TrialRecord> records;
  std::size_t begin = 0;
  int line_number = 0;
  while (begin < contents.size()) {
    ++line_number;
    const std::size_t end = contents.find('\n', begin);
    const bool last_unterminated = end == std::string::npos;
    const std::string_view line(contents.data() + begin,
                                (last_unterminated ? contents.size() : end) - begin);
    try {
      records.push_back(trialRecordFromJson(std::string(line)));
    } catch (const std::runtime_error& e) {
      const std::string prefix = path + ":" + std::to_string(line_number) + ": ";
      // An interrupted writer leaves exactly this: a last line without its newline.
      if (last_unterminated && dropped_truncated_line != nullptr) {
        *dropped_truncated_line = true;
        break;
      }
      if (last_unterminated) {
        throw std::runtime_error(
            prefix + "last line is truncated (no final newline, does not parse): " + e.what());
      }
      throw std::runtime_error(prefix + e.what());
    }
    if (last_unterminated) break;
    begin = end + 1;
  }
  return records;
}

}  // namespace

std::vector<TrialRecord> readTrialsJsonl(const std::string& path) {
  return readTrialLines(path, nullptr);
}

std::vector<TrialRecord> readTrialsJournal(const std::string& path, bool& dropped_truncated_line) {
  dropped_truncated_line = false;
  return readTrialLines(path, &dropped_truncated_line);
}

}  // namespace corridor::sim::experiment
