// The floor-plane RANSAC model gives PCL's answers exactly: its inlier count and, through it, the
// whole segmentation.
#include "nav/plane_segmentation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>

namespace corridor::nav {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using PclModel = pcl::SampleConsensusModelPerpendicularPlane<pcl::PointXYZ>;

const Eigen::Vector3f kUp = Eigen::Vector3f(0.0f, -0.978f, -0.208f).normalized();

// A floor plane in camera coordinates (y down, z forward) about 0.39 m below the camera, a little
// tilted and shifted.
Eigen::Vector4f floorPlane(std::mt19937& random) {
  std::normal_distribution<float> tilt(0.0f, 0.01f), height(0.39f, 0.002f);
  const Eigen::Vector3f normal =
      (kUp + Eigen::Vector3f(tilt(random), tilt(random), tilt(random))).normalized();
  return {normal.x(), normal.y(), normal.z(), height(random)};
}

// Points on each plane, points within a hair of `threshold` from each (where a sum taken in
// another order than PCL's, or a comparison in float, tips the answer), and points off them.
Cloud::Ptr cloudAround(const std::vector<Eigen::Vector4f>& planes, double threshold,
                       std::mt19937& random) {
  std::uniform_real_distribution<float> across(-2.0f, 2.0f), ahead(0.5f, 4.0f), hair(-1e-6f, 1e-6f),
      anywhere(-1.0f, 1.0f);
  auto cloud = std::make_shared<Cloud>();
  for (const Eigen::Vector4f& plane : planes) {
    const Eigen::Vector3f normal = plane.head<3>();
    for (int i = 0; i < 4000; ++i) {
      const Eigen::Vector3f guess(across(random), 0.0f, ahead(random));
      Eigen::Vector3f p = guess - normal * (guess.dot(normal) + plane[3]);
      const int kind = i % 4;
      if (kind == 1) p += normal * static_cast<float>(threshold + hair(random));
      if (kind == 2) p -= normal * static_cast<float>(threshold + hair(random));
      if (kind == 3) p += Eigen::Vector3f(anywhere(random), anywhere(random), anywhere(random));
      cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    }
  }
  return cloud;
}

TEST(PerpendicularPlaneModel, CountsTheInliersPclCounts) {
  std::mt19937 random(3);
  constexpr double kThreshold = 0.02;
  std::vector<Eigen::Vector4f> planes;
  for (int k = 0; k < 30; ++k) planes.push_back(floorPlane(random));
  const Cloud::Ptr cloud = cloudAround(planes, kThreshold, random);
  pcl::Indices indices;  // every point but each seventh, so that the indices matter
  for (int i = 0; i < static_cast<int>(cloud->size()); ++i) {
    if (i % 7 != 3) indices.push_back(i);
  }
  PerpendicularPlaneModel model(cloud, indices);
  model.setAxis(kUp);
  model.setEpsAngle(0.2);
  for (std::size_t k = 0; k < planes.size(); ++k) {
    SCOPED_TRACE(k);
    const Eigen::VectorXf coefficients = planes[k];
    const std::size_t expected = model.PclModel::countWithinDistance(coefficients, kThreshold);
    EXPECT_GT(expected, 1000u);
    ASSERT_EQ(expected, model.countWithinDistance(coefficients, kThreshold));
    // The selection: the same points, and the same distances (PCL keeps them for its variance).
    pcl::Indices expected_inliers, inliers;
    model.PclModel::selectWithinDistance(coefficients, kThreshold, expected_inliers);
    const double expected_variance = model.computeVariance();
    model.selectWithinDistance(coefficients, kThreshold, inliers);
    ASSERT_EQ(expected_inliers, inliers);
    EXPECT_EQ(expected_variance, model.computeVariance());
  }
  // Points at the threshold's own float: PCL compares in double, and a float comparison would
  // drop them. Such distances need sums of small terms (a plane through the camera, points
  // beside it), whose float grid is fine enough to hold float(threshold).
  auto at_threshold = std::make_shared<Cloud>();
  std::uniform_real_distribution<float> hair(-2e-8f, 2e-8f);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3f p = kUp * static_cast<float>((i % 2 == 0 ? 1 : -1) * kThreshold) +
                              Eigen::Vector3f(hair(random), hair(random), hair(random));
    at_threshold->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  PerpendicularPlaneModel small_model(at_threshold);
  small_model.setAxis(kUp);
  small_model.setEpsAngle(0.2);
  Eigen::VectorXf through_camera(4);
  through_camera << kUp, 0.0f;
  const std::size_t expected =
      small_model.PclModel::countWithinDistance(through_camera, kThreshold);
  EXPECT_GT(expected, 100u);
  EXPECT_LT(expected, 1900u);
  EXPECT_EQ(expected, small_model.countWithinDistance(through_camera, kThreshold));
  pcl::Indices expected_inliers, inliers;
  small_model.PclModel::selectWithinDistance(through_camera, kThreshold, expected_inliers);
  small_model.selectWithinDistance(through_camera, kThreshold, inliers);
  EXPECT_EQ(expected_inliers, inliers);
  // A plane outside the axis constraint (a wall) counts nothing, as PCL's model says.
  Eigen::VectorXf wall(4);
  wall << 1.0f, 0.0f, 0.0f, 1.0f;
  EXPECT_EQ(model.PclModel::countWithinDistance(wall, kThreshold), 0u);
  EXPECT_EQ(model.countWithinDistance(wall, kThreshold), 0u);
  pcl::Indices wall_inliers{1, 2, 3};
  model.selectWithinDistance(wall, kThreshold, wall_inliers);
  EXPECT_TRUE(wall_inliers.empty());
}

TEST(PlaneSegmentation, FindsThePlanePclFinds) {
  std::mt19937 random(8);
  const Cloud::Ptr cloud = cloudAround({floorPlane(random)}, 0.015, random);
  auto configure = [&](pcl::SACSegmentation<pcl::PointXYZ>& s) {
    s.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
    s.setMethodType(pcl::SAC_RANSAC);
    s.setDistanceThreshold(0.015);
    s.setMaxIterations(200);
    s.setProbability(0.99);
    s.setEpsAngle(0.2);
    s.setAxis(kUp);
    s.setOptimizeCoefficients(false);
    s.setInputCloud(cloud);
  };
  pcl::SACSegmentation<pcl::PointXYZ> pcl_segmentation;
  PlaneSegmentation segmentation;
  configure(pcl_segmentation);
  configure(segmentation);
  // Twice each: the second call must sample as the first did (a fresh model and seed per call).
  for (int call = 0; call < 2; ++call) {
    pcl::PointIndices expected_inliers, inliers;
    pcl::ModelCoefficients expected_coefficients, coefficients;
    pcl_segmentation.segment(expected_inliers, expected_coefficients);
    segmentation.segment(inliers, coefficients);
    ASSERT_GT(expected_inliers.indices.size(), 2000u);
    EXPECT_EQ(expected_inliers.indices, inliers.indices);
    EXPECT_EQ(expected_coefficients.values, coefficients.values);
  }
}

}  // namespace
}  // namespace corridor::nav
