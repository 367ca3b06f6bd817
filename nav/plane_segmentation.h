#pragma once
// PCL types: included by nav's PCL translation units and their tests only, never by a public
// header of nav/.

#include <cstddef>

#include <pcl/point_types.h>
#include <pcl/sample_consensus/sac_model_perpendicular_plane.h>
#include <pcl/segmentation/sac_segmentation.h>

namespace corridor::nav {

/// PCL's perpendicular-plane model (a plane whose normal lies near a given axis) with a faster
/// inlier count and selection that give PCL's exactly. PCL as Debian builds it has no SSE4.1, so
/// RANSAC counts through countWithinDistanceStandard, which builds each point as an Eigen vector
/// on the stack and reloads it whole: a stalled store-to-load forward per point, most of a
/// RANSAC iteration. This count does the same float arithmetic on the point's scalars.
class PerpendicularPlaneModel : public pcl::SampleConsensusModelPerpendicularPlane<pcl::PointXYZ> {
 public:
  using pcl::SampleConsensusModelPerpendicularPlane<
      pcl::PointXYZ>::SampleConsensusModelPerpendicularPlane;

  /// The number of points within `threshold` of the plane (0 for a model the axis constraint
  /// rejects), as PCL's countWithinDistance answers: |(a x + c z) + (b y + d)| < threshold, the
  /// float sums in the order of Eigen's SSE dot product of (a, b, c, d) with (x, y, z, 1),
  /// compared in double.
  [[nodiscard]] std::size_t countWithinDistance(const Eigen::VectorXf& model_coefficients,
                                                double threshold) const override;

  /// The points within `threshold` of the plane, in index order, and their distances (PCL's
  /// error_sqr_dists_, which holds distances despite its name), as PCL's selectWithinDistance
  /// chooses them: the same test as countWithinDistance.
  void selectWithinDistance(const Eigen::VectorXf& model_coefficients, double threshold,
                            pcl::Indices& inliers) override;
};

/// SACSegmentation whose SACMODEL_PERPENDICULAR_PLANE is a PerpendicularPlaneModel, set up as
/// PCL sets up its own (same cloud, indices, seed, axis and angle); every other model as PCL
/// builds it.
class PlaneSegmentation : public pcl::SACSegmentation<pcl::PointXYZ> {
 protected:
  bool initSACModel(int model_type) override;
};

}  // namespace corridor::nav
