#include "sim/point_cloud.h"

#include "core/text_file.h"

#include <pcl/io/pcd_io.h>

#include <filesystem>
#include <stdexcept>

namespace parkrl {

pcl::PointCloud<pcl::PointXYZ> scan_to_cloud(const Scan& scan) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.reserve(scan.range_m.size());
  for (size_t i = 0; i < scan.range_m.size(); ++i) {
    if (!scan.hit(i)) continue;
    const Eigen::Vector3d& p = scan.point_car_m[i];
    cloud.push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  }
  cloud.width = static_cast<uint32_t>(cloud.size());
  cloud.height = 1;
  cloud.is_dense = true;
  return cloud;
}

void write_scan_pcd(const Scan& scan, const std::string& path) {
  const pcl::PointCloud<pcl::PointXYZ> cloud = scan_to_cloud(scan);
  write_file_atomic(path, [&](const std::string& tmp) {
    pcl::PCDWriter writer;
    // PCL refuses to write an empty cloud; an empty scan is still a valid file.
    const int rc = cloud.empty() ? writer.writeASCII(tmp, cloud) : writer.writeBinary(tmp, cloud);
    if (rc != 0) throw std::runtime_error(path + ": PCL could not write the PCD file");
  });
}

}  // namespace parkrl
