// The one translation unit of sim/ that includes PCL (its headers are heavy to compile).
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "sim/io/depth_export.h"

namespace corridor::sim::io {

void writeCloudPcd(const nav::DepthFrame& frame, const std::string& path) {
  const auto& k = frame.intrinsics;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.reserve(frame.depth_m.size());
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const float z = frame.at(u, v);
      if (!std::isfinite(z)) continue;
      cloud.push_back(pcl::PointXYZ(static_cast<float>((u - k.cx_px) / k.fx_px * z),
                                    static_cast<float>((v - k.cy_px) / k.fy_px * z), z));
    }
  }
  cloud.width = static_cast<std::uint32_t>(cloud.size());
  cloud.height = 1;
  cloud.is_dense = true;
  const std::string partial = path + ".partial";
  if (pcl::io::savePCDFileBinary(partial, cloud) != 0) {
    std::filesystem::remove(partial);
    throw std::runtime_error(path + ": cannot write the point cloud");
  }
  std::filesystem::rename(partial, path);
}

}  // namespace corridor::sim::io
