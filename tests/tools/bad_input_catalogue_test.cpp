// The catalogue of bad input: every file a user writes and every CLI flag, each mistake answered
// with exit status 2 and one line naming the file, line, column and key (or the flag), never a
// crash, a stack trace or a half-written output folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/tools/cli_runner.h"

namespace corridor::testing {
namespace {

// Returns `text` with the first `from` replaced by `to`; fails the test when `from` is absent,
// so that a catalogue entry cannot silently test the unchanged file.
std::string edit(const std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in the text";
  if (at == std::string::npos) return text;
  return text.substr(0, at) + to + text.substr(at + from.size());
}

struct FileCase {
  std::string name;      // scratch file name
  std::string text;      // its content
  std::string location;  // expected "LINE:COL: key.path: problem" prefix after "PATH:"
};

class BadInputCatalogue : public ScratchFolderTest {
 protected:
  // Checks one answer: exit 2, exactly one line, starting with `prefix`, no crash report.
  static void expectOneLineError(const CliResult& r, const std::string& prefix,
                                 const std::string& what) {
    EXPECT_EQ(r.status, 2) << what << ": " << r.output;
    EXPECT_EQ(r.output.rfind(prefix, 0), 0u) << what << ": " << r.output;
    EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << what << ": one line: " << r.output;
    for (const char* crash : {"terminate", "what()", "Aborted", "Segmentation", "runtime error"})
      EXPECT_EQ(r.output.find(crash), std::string::npos) << what << ": " << r.output;
  }
};

TEST_F(BadInputCatalogue, EveryBadFileIsNamedAtItsLineColumnAndKey) {
  const std::string world =
      "name: t\ncorridor: {length_m: 14, width_m: 2, wall_height_m: 2.5}\n"
      "skirting: {height_m: 0.1, thickness_m: 0.02}\nentrance_x_m: 1\nexit_x_m: 9\n";
  const std::string robot = readWholeFile(kSource + "/worlds/robots/pioneer2at.yaml");
  ASSERT_FALSE(robot.empty());
  const std::string scenario = "name: s\nworld: " + kSource +
                               "/worlds/paper_corridor.yaml\nrobot: " + kSource +
                               "/worlds/robots/pioneer2at.yaml\nlighting: " + kSource +
                               "/scenarios/lighting/night.yaml\nstart: {x_m: 1, y_m: -0.65}\n";
  write("ok_scenario.yaml", scenario);
  const std::string study =
      "name: st\nscenario: ok_scenario.yaml\ntrials: 2\nseed: 4\nconditions:\n  - {name: night}\n";
  const std::string lighting = "name: l\nambient_spectral_irradiance_w_m2_nm: 0.1\n";
  const std::string box = "  - {size_m: [0.5, 0.5, 0.5], position_m: [5, 0]";

  const std::vector<FileCase> cases = {
      // Files that are not YAML documents at all.
      {"empty.yaml", "", "1:1: (root): the file is empty"},
      {"binary.yaml", std::string("\x00\x01\x02\xff\xfe", 5), "1:1: (root): not a YAML text file"},
      {"broken.yaml", "corridor: [1, 2\n", "2:1: (root): not valid YAML"},
      {"unknown_kind.yaml", "hello: world\n", "1:1: (root): cannot tell what this file is"},
      // World: numbers, types, keys.
      {"w_nan.yaml", edit(world, "length_m: 14", "length_m: .nan"),
       "2:22: corridor.length_m: must be a finite number, got '.nan'"},
      {"w_inf.yaml", edit(world, "width_m: 2", "width_m: .inf"),
       "2:35: corridor.width_m: must be a finite number, got '.inf'"},
      {"w_quoted.yaml", edit(world, "length_m: 14", "length_m: \"14\""),
       "2:22: corridor.length_m: expected a number, got the quoted text '14'"},
      {"w_duplicate.yaml", world + "exit_x_m: 8\n",
       "6:1: exit_x_m: duplicate key (first given on line 5)"},
      {"w_unknown.yaml", world + "colour: red\n", "6:1: colour: unknown key"},
      {"w_misspelt.yaml", edit(world, "skirting:", "skirtin:"),
       "3:1: skirting: required key is missing (is 'skirtin' a misspelling?)"},
      {"w_sequence.yaml",
       edit(world, "{length_m: 14, width_m: 2, wall_height_m: 2.5}", "[14, 2, 2.5]"),
       "2:11: corridor: expected a mapping, got a sequence"},
      {"w_exit.yaml", edit(world, "exit_x_m: 9", "exit_x_m: 0.5"),
       "5:11: exit_x_m: must be beyond entrance_x_m (1 m)"},
      {"w_runout.yaml", edit(world, "exit_x_m: 9", "exit_x_m: 13.5"),
       "5:11: exit_x_m: the walls must go on at least 4 m past the exit line (they end 0.5 m past "
       "it at length_m 14 m)"},
      // World: contradictory geometry.
      {"w_window_outside.yaml",
       world + "windows:\n  - {wall: left, center_x_m: 13.8, width_m: 1, sill_height_m: 0.9, "
               "height_m: 1}\n",
       "7:30: windows[0].center_x_m: spans x 13.3 m to 14.3 m, outside the wall (0 to 14 m)"},
      {"w_window_above.yaml",
       world + "windows:\n  - {wall: left, center_x_m: 5, width_m: 1, sill_height_m: 1.5, "
               "height_m: 1.5}\n",
       "7:75: windows[0].height_m: the window's top (3 m) is above the wall (2.5 m)"},
      {"w_window_wall.yaml",
       world + "windows:\n  - {wall: top, center_x_m: 5, width_m: 1, sill_height_m: 0.9, "
               "height_m: 1}\n",
       "7:12: windows[0].wall: must be one of left, right; got 'top'"},
      {"w_box_outside.yaml",
       world + "boxes:\n  - {size_m: [0.5, 0.5, 0.5], position_m: [5, 1.5]}\n",
       "7:43: boxes[0].position_m: the box reaches outside the corridor"},
      {"w_box_overlap.yaml",
       world + "boxes:\n" + box + "}\n  - {size_m: [0.5, 0.5, 0.5], position_m: [5.1, 0]}\n",
       "8:43: boxes[1].position_m: the box overlaps box 'box_1'"},
      {"w_box_size.yaml", world + "boxes: [{size_m: [1, -1, 1], position_m: [5, 0]}]\n",
       "6:22: boxes[0].size_m[1]: must be > 0, got -1"},
      {"w_box_mass.yaml", world + "boxes:\n" + box + ", mass_kg: -1}\n",
       "7:60: boxes[0].mass_kg: must be >= 0, got -1"},
      {"w_pillar.yaml",
       world + "pillars:\n  - {wall: right, center_x_m: 5, width_m: 0.4, depth_m: 3}\n",
       "7:57: pillars[0].depth_m: a pillar may take at most half the corridor width (1 m)"},
      {"w_door.yaml",
       world + "door_recesses:\n  - {wall: right, center_x_m: 5, width_m: -0.4, depth_m: 0.2}\n",
       "7:43: door_recesses[0].width_m: must be > 0, got -0.4"},
      // Robot.
      {"r_drive.yaml", edit(robot, "drive: skid_steer", "drive: hover"),
       "4:8: drive: must be one of differential, skid_steer; got 'hover'"},
      {"r_mass.yaml", edit(robot, "mass_kg: 12.0", "mass_kg: -12"),
       "15:12: chassis.mass_kg: must be > 0, got -12"},
      {"r_pitch.yaml", edit(robot, "pitch_deg: 12", "pitch_deg: 120"),
       "40:14: kinect.pitch_deg: must lie in [-80, 80], got 120"},
      {"r_watchdog.yaml", edit(robot, "watchdog_s: 2.0", "watchdog_s: -2"),
       "37:13: watchdog_s: must lie in [0, 60], got -2"},
      {"r_speed.yaml", edit(robot, "max_speed_mps: 0.75", "max_speed_mps: 0"),
       "26:18: limits.max_speed_mps: must be > 0, got 0"},
      {"r_missing.yaml", edit(robot, "  diameter_m: 0.215\n", ""),
       "17:3: wheels.diameter_m: required key is missing"},
      {"r_track.yaml", edit(robot, "track_m: 0.400", "track_m: 2.0"),
       "19:12: wheels.track_m: the wheels stick out of the footprint width"},
      // Lighting.
      {"l_ambient.yaml", edit(lighting, "0.1", "-1"),
       "2:38: ambient_spectral_irradiance_w_m2_nm: must be >= 0, got -1"},
      {"l_azimuth.yaml",
       lighting + "sun: {azimuth_deg: .nan, elevation_deg: 30, window_transmission: 1}\n",
       "3:20: sun.azimuth_deg: must be a finite number, got '.nan'"},
      {"l_elevation.yaml",
       lighting + "sun: {azimuth_deg: 90, elevation_deg: -5, window_transmission: 1}\n",
       "3:39: sun.elevation_deg: must lie in [0, 90], got -5"},
      // Scenario: missing includes and contradictions with the world.
      {"s_missing_world.yaml", edit(scenario, "paper_corridor.yaml", "no_such_world.yaml"),
       "2:8: world: no such file: " + kSource + "/worlds/no_such_world.yaml"},
      {"s_directory.yaml", edit(scenario, "worlds/paper_corridor.yaml", "worlds"),
       "2:8: world: is a directory, not a file: " + kSource + "/worlds"},
      {"s_td.yaml", scenario + "navigation:\n  follow_wall: {target_distance_m: 3.0}\n",
       "7:36: navigation.follow_wall.target_distance_m: plus the robot's half width must be < "
       "corridor_width_m, got 3"},
      {"s_start_in_box.yaml",
       edit(scenario, "start: {x_m: 1, y_m: -0.65}", "start: {x_m: 6.0, y_m: -0.95}"),
       "5:8: start: the robot starts inside or against box 'box_on_path'"},
      {"s_start_outside.yaml",
       edit(scenario, "start: {x_m: 1, y_m: -0.65}", "start: {x_m: 1, y_m: -3}"),
       "5:22: start.y_m: must lie in [-1.25, 1.25], got -3"},
      {"s_start_past_exit.yaml",
       edit(scenario, "start: {x_m: 1, y_m: -0.65}", "start: {x_m: 14.5, y_m: -0.65}"),
       "5:14: start.x_m: must lie in [0, 14), got 14.5"},
      {"s_rate.yaml", scenario + "kinect: {rate_hz: -30}\n",
       "6:19: kinect.rate_hz: must lie in [1, 120], got -30"},
      {"s_resolution.yaml", scenario + "kinect: {resolution: xga}\n",
       "6:22: kinect.resolution: must be one of vga, qvga"},
      {"s_time.yaml", scenario + "success: {time_limit_s: 0}\n",
       "6:25: success.time_limit_s: must be > 0, got 0"},
      {"s_seed.yaml", scenario + "seed: -3\n",
       "6:7: seed: must be a whole number from 0 to 2^64 - 1, got '-3'"},
      {"s_seed_big.yaml", scenario + "seed: 18446744073709551616\n",
       "6:7: seed: must be a whole number from 0 to 2^64 - 1, got '18446744073709551616'"},
      {"s_jitter.yaml", scenario + "randomise: {start_x_jitter_m: -0.1}\n",
       "6:31: randomise.start_x_jitter_m: must be >= 0, got -0.1"},
      {"s_nd_key.yaml", scenario + "navigation: {nd: {safety_distance_m: -1}}\n",
       "6:19: navigation.nd.safety_distance_m: unknown key"},
      {"s_speed.yaml", scenario + "navigation: {velocity: {max_linear_mps: 5}}\n",
       "6:41: navigation.velocity.max_linear_mps: exceeds the robot's max_speed_mps (0.75 m/s)"},
      {"s_lighting.yaml",
       scenario + "lighting_overrides: {ambient_spectral_irradiance_w_m2_nm: .inf}\n",
       "6:59: lighting_overrides.ambient_spectral_irradiance_w_m2_nm: must be a finite number"},
      // Study.
      {"st_trials.yaml", edit(study, "trials: 2", "trials: -1"),
       "3:9: trials: must lie in [1, 1000000], got -1"},
      {"st_empty.yaml", edit(study, "conditions:\n  - {name: night}\n", "conditions: []\n"),
       "5:13: conditions: a study needs at least one condition"},
      {"st_twice.yaml", study + "  - {name: night}\n",
       "7:12: conditions[1].name: the condition 'night' is listed twice"},
      {"st_name.yaml", edit(study, "{name: night}", "{name: 'a b'}"),
       "6:12: conditions[0].name: a condition name must be a non-empty word"},
      {"st_paper.yaml",
       edit(study, "{name: night}", "{name: night, paper: {successes: 40, trials: 30}}"),
       "6:38: conditions[0].paper.successes: must lie in [0, 30], got 40"},
      {"st_scenario.yaml", edit(study, "ok_scenario.yaml", "nope.yaml"),
       "2:11: scenario: no such file: " + (dir_ / "nope.yaml").string()},
      {"st_sun_range.yaml",
       edit(study, "{name: night}", "{name: night, sun_range: {azimuth_deg: [100, 90]}}"),
       "6:44: conditions[0].sun_range.azimuth_deg: expected [min, max] with min <= max"},
      {"st_baseline.yaml", edit(study, "{name: night}", "{name: night, baseline: dusk}"),
       "6:29: conditions[0].baseline: no condition of the study is named 'dusk'"},
      {"st_sun_compass.yaml",
       edit(study, "{name: night}",
            "{name: night, sun_range: {azimuth_deg: [90, 100], compass_azimuth_deg: [170, 190]}}"),
       "6:76: conditions[0].sun_range.compass_azimuth_deg: give azimuth_deg (in the world) or "
       "compass_azimuth_deg, not both"},
      {"st_worlds.yaml", study + "worlds: [nope.yaml]\n", "7:10: worlds[0]: no such file"},
  };
  ASSERT_GE(cases.size(), 40u);
  for (const FileCase& c : cases) {
    const std::string path = write(c.name, c.text);
    expectOneLineError(runCli("validate " + path), path + ":" + c.location, c.name);
  }
  const std::string folder = (dir_ / "a_folder").string();
  std::filesystem::create_directories(folder);
  expectOneLineError(runCli("validate " + folder), folder + ":1:1: (root): cannot read", "folder");
  expectOneLineError(runCli("study " + write("scenario_as_study.yaml", scenario) + " --out " +
                            (dir_ / "out").string()),
                     (dir_ / "scenario_as_study.yaml").string() +
                         ":1:1: (root): this is a scenario file, not a study",
                     "scenario given to study");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out")) << "nothing is written for a bad study";
}

TEST_F(BadInputCatalogue, EveryBadFlagIsNamed) {
  const std::string study = kSource + "/scenarios/table1.yaml";
  const std::string scenario = kSource + "/scenarios/paper_trial.yaml";
  const std::string world = kSource + "/worlds/paper_corridor.yaml";
  const std::string robot = kSource + "/worlds/robots/pioneer2at.yaml";
  const std::string out = (dir_ / "out").string();
  struct FlagCase {
    std::string arguments;
    std::string prefix;
  };
  const std::vector<FlagCase> cases = {
      {"study " + study + " --shard 3/2 --out " + out,
       "corridor-sim: --shard 3/2: K must be below N"},
      {"study " + study + " --shard x --out " + out, "corridor-sim: --shard x: expected K/N"},
      {"study " + study + " --trials -1 --out " + out, "corridor-sim: --trials: Value -1"},
      {"study " + study + " --trials 0 --out " + out, "corridor-sim: --trials: Value 0"},
      {"study " + study + " --threads 0 --out " + out, "corridor-sim: --threads: Value 0"},
      {"study " + study, "corridor-sim: study: give a STUDY file and --out DIR, or --resume DIR"},
      {"study --resume " + dir_.string(), "corridor-sim: --resume: "},
      {"study " + study + " --resume " + out, "corridor-sim: study excludes --resume"},
      {"study " + study + " --out " + kSource + "/README.md",
       "corridor-sim: --out: " + kSource + "/README.md: is a file, not a folder"},
      {"run " + scenario + " --seed -5", "corridor-sim: --seed: must be a whole number"},
      {"run " + scenario + " --seed 99999999999999999999999",
       "corridor-sim: --seed: must be a whole number"},
      {"run " + scenario + " --seed abc", "corridor-sim: --seed: must be a whole number"},
      {"run " + study + " --condition nope --seed 3",
       "corridor-sim: --condition nope: the study has no such condition"},
      {"run " + study + " --seed 3", "corridor-sim: run: a study file needs --condition"},
      {"run " + study + " --condition night --seed 3", "corridor-sim: --seed: no trial"},
      {"run " + scenario + " --bag " + dir_.string(),
       "corridor-sim: run: --bag " + dir_.string() + ": is a folder, not a file"},
      {"run " + scenario + " --bag " + out + "/trial.bag",
       "corridor-sim: run: --bag " + out + "/trial.bag: no folder " + out},
      {"run " + scenario + " --bag " + scenario,
       "corridor-sim: run: --bag " + scenario + ": the file exists (--overwrite replaces it)"},
      {"run " + scenario + " --bag t.bag --bag-depth 8UC1",
       "corridor-sim: --bag-depth: 8UC1 not in"},
      {"run " + scenario + " --bag t.bag --bag-points-every -1",
       "corridor-sim: --bag-points-every: Value -1"},
      {"navigate " + scenario, "corridor-sim: --out is required"},
      {"navigate " + scenario + " --out " + out + " --camera-height nan",
       "corridor-sim: --camera-height: must be a finite number"},
      {"navigate " + scenario + " --out " + out + " --scenario " + scenario + " --robot " + robot,
       "corridor-sim: --scenario excludes --robot"},
      {"navigate " + scenario + " --out " + out + " --camera-height -1",
       "corridor-sim: navigate: --camera-height/--camera-pitch-deg: "},
      {"video " + scenario + " --view side --out " + out + ".mp4",
       "corridor-sim: --view: side not in"},
      {"video " + scenario + " --fps 0 --out " + out + ".mp4", "corridor-sim: --fps: Value 0"},
      {"video " + scenario, "corridor-sim: --out is required"},
      {"video " + scenario + " --out " + out + "/v.mp4",
       "corridor-sim: video: --out " + out + "/v.mp4: no folder " + out},
      {"video " + scenario + " --out " + scenario,
       "corridor-sim: video: --out " + scenario + ": the file exists (--overwrite replaces it)"},
      {"study " + study + " --videos some --out " + out, "corridor-sim: --videos: some not in"},
      {"capture " + world + " " + robot + " --x nan --out " + out,
       "corridor-sim: --x: must be a finite number, got nan"},
      {"capture " + world + " " + robot + " --resolution xga --out " + out,
       "corridor-sim: --resolution: xga not in"},
      {"drive " + world + " " + robot + " --v inf", "corridor-sim: --v: must be a finite number"},
      {"drive " + world + " " + robot + " --seconds abc", "corridor-sim: --seconds:"},
      {"merge " + dir_.string() + " --out " + out, "corridor-sim: merge: "},
      {"fly", "corridor-sim: The following argument was not expected: fly"},
  };
  for (const FlagCase& c : cases) expectOneLineError(runCli(c.arguments), c.prefix, c.arguments);
  EXPECT_FALSE(std::filesystem::exists(out)) << "a rejected command writes nothing";
}

TEST_F(BadInputCatalogue, EveryBadKernelPathVariableIsNamed) {
  const std::string out = (dir_ / "out").string();
  const std::string run = "run " + kSource + "/scenarios/paper_trial.yaml --out " + out;
  expectOneLineError(runCli(run, "CORRIDOR_VECTOR_ISA=avx3"),
                     "corridor-sim: CORRIDOR_VECTOR_ISA: expected avx512, avx2 or baseline, got "
                     "'avx3'",
                     "CORRIDOR_VECTOR_ISA=avx3");
  expectOneLineError(runCli(run, "CORRIDOR_EMBREE_ISA=neon"),
                     "corridor-sim: CORRIDOR_EMBREE_ISA: expected avx512, avx2, sse4.2 or sse2, "
                     "got 'neon'",
                     "CORRIDOR_EMBREE_ISA=neon");
  for (const char* value : {"", "a/b", "trials.jsonl:0", "trials.jsonl:x"}) {
    expectOneLineError(runCli(run, std::string("CORRIDOR_TEST_FAIL_WRITE='") + value + "'"),
                       std::string("corridor-sim: CORRIDOR_TEST_FAIL_WRITE='") + value +
                           "': expected FILE_NAME or FILE_NAME:N",
                       value);
  }
  EXPECT_FALSE(std::filesystem::exists(out)) << "a rejected command writes nothing";
}

}  // namespace
}  // namespace corridor::testing
