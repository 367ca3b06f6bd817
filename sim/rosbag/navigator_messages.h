#pragma once

#include <string>

#include "nav/navigator.h"
#include "sim/rosbag/bag_writer.h"

namespace corridor::sim::rosbag {

/// The topics of what the navigator decided each frame.
struct NavigatorTopics {
  std::string cmd_vel = "/cmd_vel";                         ///< geometry_msgs/Twist
  std::string local_map = "/corridor/local_map";            ///< nav_msgs/OccupancyGrid
  std::string skirting_lines = "/corridor/skirting_lines";  ///< visualization_msgs/MarkerArray
  std::string nd = "/corridor/nd";                          ///< visualization_msgs/MarkerArray
};

/// Writes the navigator's last frame at `stamp_s`: its command; its obstacle grid in the odometry
/// frame its cells are aligned with (-1 unknown, else the occupancy in percent); the skirting
/// lines it found (base_link, from the inlier extent's start to its end); and the Nearness
/// Diagram: the follow-wall goal, the direction of motion theta_v, the chosen region as a fan of
/// its sectors and the status and situation as text. Each marker array starts by deleting the
/// previous frame's markers.
void writeNavigatorMessages(BagWriter& writer, const NavigatorTopics& topics, double stamp_s,
                            const nav::Navigator& navigator);

}  // namespace corridor::sim::rosbag
