// Private: slamnav values to MRPT types.
#pragma once

#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>

#include "slamnav/common/Pose2.h"

namespace slamnav::mapping::detail {

inline mrpt::poses::CPose2D toMrpt2D(const common::Pose2& p) { return {p.x, p.y, p.yaw}; }
inline mrpt::poses::CPose3D toMrpt3D(const common::Pose2& p) { return mrpt::poses::CPose3D(toMrpt2D(p)); }
inline common::Pose2 fromMrpt(const mrpt::poses::CPose3D& p) { return {p.x(), p.y(), p.yaw()}; }

}  // namespace slamnav::mapping::detail
