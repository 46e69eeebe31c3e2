// Scans as PCL point clouds, and PCD files for the usual point-cloud tools.
// Include only from .cpp files: PCL's headers are heavy (docs/toolchain.md).
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

#include "sim/scan.h"

namespace parkrl {

// The rays that hit something, in the car frame (metres); unorganised
// (width = hits, height = 1), dense.
pcl::PointCloud<pcl::PointXYZ> scan_to_cloud(const Scan& scan);

// Writes binary PCD atomically (temporary file, then rename). Throws
// std::runtime_error naming the path on failure.
void write_scan_pcd(const Scan& scan, const std::string& path);

}  // namespace parkrl
