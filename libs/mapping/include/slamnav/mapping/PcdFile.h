// Point cloud as PCL's PCD v0.7 (binary, FIELDS x y z [intensity]), which
// pcl::io::loadPCDFile, pcl_viewer and CloudCompare read. Written atomically
// without PCL (PCL headers cost ~35 s per translation unit).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace slamnav::mapping {

/// `intensity` empty or one per point.
void writePointCloudPcd(const std::string& path, const Eigen::Matrix3Xf& points,
                        const std::vector<float>& intensity = {});

}  // namespace slamnav::mapping
