// RANSAC's floor-plane model: PCL's, with an inlier count that does PCL's arithmetic without
// its per-point stack round trip.
#include "nav/plane_segmentation.h"

#include <cmath>

#include <pcl/sample_consensus/model_types.h>

namespace corridor::nav {

std::size_t PerpendicularPlaneModel::countWithinDistance(const Eigen::VectorXf& model_coefficients,
                                                         double threshold) const {
  if (!isModelValid(model_coefficients)) return 0;
  const float a = model_coefficients[0], b = model_coefficients[1], c = model_coefficients[2],
              d = model_coefficients[3];
  const pcl::PointXYZ* points = input_->points.data();
  std::size_t inliers = 0;
  for (const pcl::index_t i : *indices_) {
    const pcl::PointXYZ& p = points[i];
    // Eigen's SSE dot product of (a, b, c, d) and (x, y, z, 1): the lane products, then the
    // high half added to the low half, then the two sums: (a x + c z) + (b y + d 1).
    const float distance = (a * p.x + c * p.z) + (b * p.y + d);
    inliers += static_cast<double>(std::abs(distance)) < threshold ? 1 : 0;
  }
  return inliers;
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
