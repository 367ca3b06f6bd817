// What a trial measures per frame for the failure cause: how far the followed line lies from the
// true skirting (a corrupted line is wrong_line), and which bodies a frame had in view and in its
// obstacle grid.
#include "sim/experiment/frame_evidence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace corridor::sim {
namespace {

using experiment::SolidFootprint;

// The right skirting of a 2.5 m corridor: a 15 mm board whose face is at y = -1.235.
SolidFootprint rightSkirting(double x0 = 0.0, double x1 = 15.0) {
  return {"skirting_right", {0.5 * (x0 + x1), -1.2425}, 0.0, {0.5 * (x1 - x0), 0.0075}, false};
}

// A detected line through two world points, as perception would give it in the base frame of
// the robot at `pose`.
nav::SkirtingLine lineThrough(const nav::Pose2& pose, Eigen::Vector2d a, Eigen::Vector2d b) {
  const auto toBase = [&](const Eigen::Vector2d& p) {
    const nav::Pose2 q = pose.inverse().compose({p.x(), p.y(), 0.0});
    return Eigen::Vector2d(q.x_m, q.y_m);
  };
  nav::SkirtingLine line;
  line.found = true;
  line.start_m = toBase(a);
  line.end_m = toBase(b);
  return line;
}

const nav::Pose2 kPose{3.0, -0.55, 0.2};

TEST(FrameEvidence, TheTrueSkirtingLineHasNoError) {
  const auto line = lineThrough(kPose, {3.6, -1.235}, {6.0, -1.235});
  EXPECT_NEAR(experiment::skirtingLineError(line, kPose, {rightSkirting()}), 0.0, 1e-9);
}

TEST(FrameEvidence, ALineShiftedOffTheSkirtingIsWrongLine) {
  // The front edge of a box 0.3 m inside the wall, taken for the skirting.
  const auto corrupted = lineThrough(kPose, {3.6, -0.935}, {6.0, -0.935});
  const double error = experiment::skirtingLineError(corrupted, kPose, {rightSkirting()});
  EXPECT_NEAR(error, 0.3, 1e-9);

  // Fed to the rules as the last frames of a failed trial, it names the wrong line.
  experiment::TrialRecord r;
  r.outcome = experiment::TrialOutcome::kTimeout;
  r.time_s = 10.0;
  for (int i = 0; i <= 100; ++i) r.trajectory.push_back({0.1 * i, 0.5 * 0.1 * i, -0.5, 0.0});
  std::vector<experiment::FrameEvidence> frames;
  for (int i = 0; i < 60; ++i) {
    experiment::FrameEvidence f;
    f.t_s = 10.0 - i / 30.0;
    f.followed_line_found = true;
    f.followed_line_error_m = error;
    frames.insert(frames.begin(), f);
  }
  EXPECT_EQ(experiment::failureCause(r, frames), experiment::FailureCause::kWrongLine);
  const auto truth = lineThrough(kPose, {3.6, -1.235}, {6.0, -1.235});
  for (auto& f : frames)
    f.followed_line_error_m = experiment::skirtingLineError(truth, kPose, {rightSkirting()});
  EXPECT_EQ(experiment::failureCause(r, frames), experiment::FailureCause::kUnknown);
}

TEST(FrameEvidence, ALineAcrossADoorRecessIsJudgedByMostOfItsLength) {
  // A 0.95 m door recess, 0.25 m deep, from x 4.3 to 5.25: the skirting turns into it, so two of
  // the nine samples (x 4.5 and 5.0) lie 0.2 and 0.25 m from any board. The median ignores them.
  const std::vector<SolidFootprint> skirting = {
      rightSkirting(0.0, 4.3),
      rightSkirting(5.25, 15.0),
      {"door_skirting_back", {4.775, -1.4925}, 0.0, {0.475, 0.0075}, false}};
  const auto line = lineThrough(kPose, {3.0, -1.235}, {7.0, -1.235});
  EXPECT_NEAR(experiment::skirtingLineError(line, kPose, skirting), 0.0, 1e-9);
}

TEST(FrameEvidence, ALineNotFoundHasNoError) {
  EXPECT_TRUE(std::isnan(experiment::skirtingLineError({}, kPose, {rightSkirting()})));
}

TEST(FrameEvidence, BodiesInViewAndInTheGrid) {
  const std::vector<SolidFootprint> solids = {{"floor", {7.5, 0.0}, 0.0, {7.5, 1.25}, true},
                                              {"box", {2.0, 0.0}, 0.0, {0.2, 0.2}, false},
                                              {"wall_right", {7.5, -1.31}, 0.0, {7.5, 0.06}, false},
                                              {"box_far", {14.0, 0.5}, 0.0, {0.2, 0.2}, false}};
  // The robot at the odometry origin saw the box's near face (x 1.8) twice.
  nav::OccupancyGrid grid;
  for (int frame = 0; frame < 2; ++frame) {
    for (double y = -0.18; y <= 0.18; y += 0.04) grid.addObstacle({1.8, y});
    grid.commitFrame();
  }
  // 1000 pixels: 50 on the box, 200 on the wall, 700 on the floor, 50 on nothing.
  std::vector<std::int32_t> ids(1000, 0);
  for (int i = 0; i < 50; ++i) ids[i] = 1;
  for (int i = 50; i < 250; ++i) ids[i] = 2;
  for (int i = 950; i < 1000; ++i) ids[i] = -1;

  const auto bodies = experiment::bodyEvidence(ids, grid, {0.0, 0.0, 0.0}, solids, 0.05);
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[0].body, "box");
  EXPECT_DOUBLE_EQ(bodies[0].view_fraction, 0.05);
  EXPECT_TRUE(bodies[0].in_grid);
  EXPECT_EQ(bodies[1].body, "wall_right");
  EXPECT_DOUBLE_EQ(bodies[1].view_fraction, 0.2);
  EXPECT_FALSE(bodies[1].in_grid);

  // The grid's cells are placed by the true pose: 1 m further on, they lie on no box.
  const auto moved = experiment::bodyEvidence(ids, grid, {1.0, 0.0, 0.0}, solids, 0.05);
  ASSERT_EQ(moved.size(), 2u);
  EXPECT_FALSE(moved[0].in_grid);
}

}  // namespace
}  // namespace corridor::sim
