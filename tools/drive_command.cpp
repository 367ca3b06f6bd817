#include "tools/drive_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "sim/experiment/trial_record_json.h"
#include "sim/physics/pioneer.h"
#include "sim/physics/world.h"
#include "sim/spec/robot_spec.h"
#include "sim/spec/spec_error.h"
#include "sim/spec/world_spec.h"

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
  robot.command({options.linear_mps, options.angular_radps});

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
    robot.beforePhysicsStep();
    world.step();
    robot.afterPhysicsStep();
  }

  if (!options.trajectory_csv.empty()) {
    try {
      sim::experiment::writeFileAtomically(options.trajectory_csv, csv.str());
    } catch (const std::exception& e) {
      errors << options.trajectory_csv << ": cannot write the trajectory (" << e.what() << ")\n";
      return 2;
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

}  // namespace corridor::tools
