// The one translation unit of sim/ that includes PCL (its headers are heavy to compile).
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstring>

#include "sim/io/atomic_file.h"
#include "sim/io/depth_export.h"

namespace corridor::sim::io {

namespace {

// The binary PCD file of `cloud` as PCL's savePCDFileBinary lays it out (its header, then x, y
// and z of each point without the padding), in memory: PCL's writer maps the file and reports a
// full disk as a bus error or a bare "Error during raw_fallocate".
std::string binaryPcd(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  std::string bytes = pcl::PCDWriter().generateHeader(cloud) + "DATA binary\n";
  const std::size_t header = bytes.size();
  constexpr std::size_t kPointBytes = 3 * sizeof(float);
  bytes.resize(header + cloud.size() * kPointBytes);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const pcl::PointXYZ& p = cloud[i];
    const float xyz[3] = {p.x, p.y, p.z};
    std::memcpy(bytes.data() + header + i * kPointBytes, xyz, kPointBytes);
  }
  return bytes;
}

}  // namespace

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
  writeFileAtomically(path, binaryPcd(cloud));
}

}  // namespace corridor::sim::io
