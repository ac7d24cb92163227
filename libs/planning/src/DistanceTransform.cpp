// The one place that includes OpenCV: cv::distanceTransform (DIST_L2 with
// DIST_MASK_PRECISE is the exact Felzenszwalb–Huttenlocher transform).
#include "slamnav/planning/DistanceTransform.h"

#include <algorithm>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace slamnav::planning {

std::vector<float> distanceToMarked(const std::vector<std::uint8_t>& mask, int width, int height) {
  std::vector<float> out(mask.size(), std::numeric_limits<float>::infinity());
  if (std::none_of(mask.begin(), mask.end(), [](std::uint8_t m) { return m != 0; })) return out;
  // OpenCV measures the distance to the nearest *zero* pixel: invert the mask.
  cv::Mat src(height, width, CV_8UC1);
  for (std::size_t i = 0; i < mask.size(); ++i) src.data[i] = mask[i] ? 0 : 255;
  cv::Mat dst(height, width, CV_32FC1, out.data());
  cv::distanceTransform(src, dst, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  if (dst.data != reinterpret_cast<uchar*>(out.data())) dst.copyTo(cv::Mat(height, width, CV_32FC1, out.data()));
  return out;
}

}  // namespace slamnav::planning
