// RANSAC's floor-plane model: PCL's, with an inlier count and selection that do PCL's arithmetic
// without its per-point stack round trip.
#include "nav/plane_segmentation.h"

#include <cmath>

#include <pcl/sample_consensus/model_types.h>

namespace corridor::nav {

namespace {

// PCL's distance of a point from the plane (a, b, c, d): Eigen's SSE dot product of (a, b, c, d)
// and (x, y, z, 1), the lane products, then the high half added to the low half, then the two
// sums: |(a x + c z) + (b y + d 1)|.
struct PlaneDistance {
  float a, b, c, d;
  explicit PlaneDistance(const Eigen::VectorXf& coefficients)
      : a(coefficients[0]), b(coefficients[1]), c(coefficients[2]), d(coefficients[3]) {}
  float operator()(const pcl::PointXYZ& p) const {
    return std::abs((a * p.x + c * p.z) + (b * p.y + d));
  }
};

}  // namespace

std::size_t PerpendicularPlaneModel::countWithinDistance(const Eigen::VectorXf& model_coefficients,
                                                         double threshold) const {
  if (!isModelValid(model_coefficients)) return 0;
  const PlaneDistance distance(model_coefficients);
  const pcl::PointXYZ* points = input_->points.data();
  std::size_t inliers = 0;
  // Compared in double, as PCL compares its float distance with the double threshold.
  for (const pcl::index_t i : *indices_) {
    inliers += static_cast<double>(distance(points[i])) < threshold ? 1 : 0;
  }
  return inliers;
}

void PerpendicularPlaneModel::selectWithinDistance(const Eigen::VectorXf& model_coefficients,
                                                   double threshold, pcl::Indices& inliers) {
  inliers.clear();
  if (!isModelValid(model_coefficients)) return;
  error_sqr_dists_.clear();
  inliers.reserve(indices_->size());
  error_sqr_dists_.reserve(indices_->size());
  const PlaneDistance distance(model_coefficients);
  const pcl::PointXYZ* points = input_->points.data();
  for (const pcl::index_t i : *indices_) {
    const float d = distance(points[i]);
    if (static_cast<double>(d) < threshold) {
      inliers.push_back(i);
      error_sqr_dists_.push_back(static_cast<double>(d));
    }
  }
}

bool PlaneSegmentation::initSACModel(int model_type) {
  if (model_type != pcl::SACMODEL_PERPENDICULAR_PLANE) {
    return pcl::SACSegmentation<pcl::PointXYZ>::initSACModel(model_type);
  }
  // PCL's own set-up of this model type (SACSegmentation::initSACModel), with the model swapped.
  model_.reset();
  auto model = std::make_shared<PerpendicularPlaneModel>(input_, *indices_, random_);
  if (axis_ != Eigen::Vector3f::Zero() && model->getAxis() != axis_) model->setAxis(axis_);
  if (eps_angle_ != 0.0 && model->getEpsAngle() != eps_angle_) model->setEpsAngle(eps_angle_);
  model_ = model;
  return true;
}

}  // namespace corridor::nav
