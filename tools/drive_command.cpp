#include "tools/drive_command.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>

#include "sim/experiment/trial_record_json.h"
#include "sim/io/atomic_file.h"
#include "sim/physics/pioneer.h"
#include "sim/physics/world.h"
#include "sim/spec/robot_spec.h"
#include "sim/spec/spec_error.h"
#include "sim/spec/world_spec.h"
#include "tools/cli_flags.h"
#include "tools/io_failure.h"

namespace corridor::tools {

namespace {
constexpr double kTrajectoryPeriodS = 0.1;  // 10 Hz, as trials record
}

int runDrive(const DriveOptions& options, std::ostream& out, std::ostream& errors) {
  sim::spec::WorldSpec world_spec;
  sim::spec::RobotSpec robot_spec;
  try {
    world_spec = sim::spec::loadWorldSpec(options.world_file);
    robot_spec = sim::spec::loadRobotSpec(options.robot_file);
  } catch (const sim::spec::SpecError& e) {
    errors << e.what() << '\n';
    return 2;
  }
  sim::physics::World world(world_spec);
  const nav::Pose2 start{
      std::isnan(options.start_x_m) ? world_spec.entrance_x_m : options.start_x_m,
      options.start_y_m, options.start_yaw_rad};
  sim::physics::Pioneer robot(world, robot_spec, start);

  std::ostringstream csv;
  csv << "t_s,x_m,y_m,yaw_rad,odom_x_m,odom_y_m,odom_yaw_rad,v_mps,w_radps\n";
  csv << std::setprecision(9);
  const auto steps = static_cast<long>(std::llround(options.duration_s / world.physics().dt_s));
  const auto record_every =
      std::max<long>(1, std::lround(kTrajectoryPeriodS / world.physics().dt_s));
  for (long i = 0; i <= steps; ++i) {
    if (i % record_every == 0) {
      const nav::Pose2 truth = robot.groundTruthPose();
      const nav::Pose2& odom = robot.odometry().pose();
      const nav::VelocityCommand v = robot.measuredVelocity();
      csv << world.time() << ',' << truth.x_m << ',' << truth.y_m << ',' << truth.yaw_rad << ','
          << odom.x_m << ',' << odom.y_m << ',' << odom.yaw_rad << ',' << v.linear_mps << ','
          << v.angular_radps << '\n';
    }
    if (i == steps) break;
    // Re-sent every step, as a client holding a command does, so the watchdog never halts it.
    robot.command({options.linear_mps, options.angular_radps});
    robot.beforePhysicsStep();
    world.step();
    robot.afterPhysicsStep();
  }

  if (!options.trajectory_csv.empty()) {
    try {
      sim::io::writeFileAtomically(options.trajectory_csv, csv.str());
    } catch (const sim::io::IoError& e) {
      return reportIoError("drive: --trajectory", e, errors);
    }
  }

  const nav::Pose2 truth = robot.groundTruthPose();
  const nav::Pose2& odom = robot.odometry().pose();
  out << std::fixed << std::setprecision(3);
  out << "robot " << robot_spec.name << " in " << world_spec.name << ", " << options.duration_s
      << " s at v = " << options.linear_mps << " m/s, w = " << options.angular_radps << " rad/s\n";
  out << "ended at x " << truth.x_m << " m, y " << truth.y_m << " m, yaw " << truth.yaw_rad
      << " rad (odometry: " << odom.x_m << ", " << odom.y_m << ", " << odom.yaw_rad << ")\n";
  out << "path " << robot.odometry().pathLength() << " m; odometry position error "
      << std::hypot(odom.x_m - truth.x_m, odom.y_m - truth.y_m) << " m\n";
  if (robot.contacts().empty()) {
    out << "no contacts\n";
  } else {
    for (const auto& c : robot.contacts()) {
      out << "contact: " << c.robot_part << " touched " << c.other_body << " from " << c.start_s
          << " s to " << c.end_s << " s, peak impulse " << c.peak_impulse_ns << " N s\n";
    }
  }
  return 0;
}

Subcommand addDriveCommand(CLI::App& app) {
  struct Flags {
    DriveOptions options;
    double yaw_deg = 0.0;
  };
  auto flags = std::make_shared<Flags>();
  DriveOptions& o = flags->options;
  o.start_x_m = std::numeric_limits<double>::quiet_NaN();
  auto* command = app.add_subcommand(
      "drive",
      "Hold one (v, w) command in a world, open loop, with Bullet physics; report the end");
  command->add_option("world", o.world_file, "world YAML")->required();
  command->add_option("robot", o.robot_file, "robot YAML")->required();
  command->add_option("--v", o.linear_mps, "forward speed, m/s")
      ->capture_default_str()
      ->check(finiteNumber());
  command->add_option("--w", o.angular_radps, "turn rate, rad/s")
      ->capture_default_str()
      ->check(finiteNumber());
  command->add_option("--seconds", o.duration_s, "simulated duration, s")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str()
      ->check(finiteNumber());
  command->add_option("--start-x", o.start_x_m, "start x, m (default: the entrance)")
      ->check(finiteNumber());
  command->add_option("--start-y", o.start_y_m, "start y, m")
      ->capture_default_str()
      ->check(finiteNumber());
  command->add_option("--start-yaw-deg", flags->yaw_deg, "start heading, deg")
      ->capture_default_str()
      ->check(finiteNumber());
  command->add_option("--trajectory", o.trajectory_csv,
                      "write the 10 Hz trajectory (truth and odometry) to this CSV file");
  return {command, [flags] {
            flags->options.start_yaw_rad = flags->yaw_deg * std::numbers::pi / 180.0;
            return runDrive(flags->options, std::cout, std::cerr);
          }};
}

}  // namespace corridor::tools
