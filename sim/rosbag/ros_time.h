#pragma once

// Simulated seconds as ROS times, for the C++17 files that include ROS headers only.

#include <ros/time.h>

#include <algorithm>

namespace corridor::sim::rosbag {

/// A header stamp: the simulated time, to the nearest nanosecond.
inline ros::Time rosTime(double stamp_s) { return ros::Time(std::max(stamp_s, 0.0)); }

/// The time a message is filed under in a bag, which cannot be 0: its stamp, at least 1 ns.
inline ros::Time bagTime(double stamp_s) { return std::max(rosTime(stamp_s), ros::TIME_MIN); }

}  // namespace corridor::sim::rosbag
