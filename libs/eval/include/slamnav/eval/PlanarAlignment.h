// Best rigid planar alignment (rotation + translation, no scale) of two
// corresponding point sets: the 2D case of Umeyama (1991) / Horn (1987).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "slamnav/common/Pose2.h"

namespace slamnav::eval {

/// T_dst_src minimising sum |dst_i - T * src_i|^2; nullopt for fewer than 2
/// pairs or when all source points coincide (rotation undetermined).
std::optional<common::Pose2> alignPlanar(const std::vector<Eigen::Vector2d>& src,
                                         const std::vector<Eigen::Vector2d>& dst);

}  // namespace slamnav::eval
