// Exact Euclidean distance transform of a binary mask (OpenCV underneath, in
// DistanceTransform.cpp only).
#pragma once

#include <cstdint>
#include <vector>

namespace slamnav::planning {

/// For every cell of a width x height row-major mask, the distance in cells to
/// the nearest cell whose mask value is non-zero (0 on those cells). Without
/// any such cell every distance is +infinity.
std::vector<float> distanceToMarked(const std::vector<std::uint8_t>& mask, int width, int height);

}  // namespace slamnav::planning
