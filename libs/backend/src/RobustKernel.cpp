// Huber, Cauchy and DCS kernels and their factory.
#include "slamnav/backend/RobustKernel.h"

#include <cassert>
#include <cmath>

namespace slamnav::backend {

RobustValue HuberKernel::evaluate(double s) const {
  const double d2 = width_ * width_;
  if (s <= d2) return {s, 1.0};
  const double root = std::sqrt(s);
  return {2.0 * width_ * root - d2, width_ / root};
}

RobustValue CauchyKernel::evaluate(double s) const {
  const double c2 = width_ * width_;
  return {c2 * std::log1p(s / c2), 1.0 / (1.0 + s / c2)};
}

RobustValue DcsKernel::evaluate(double s) const {
  const double scale = 2.0 * width_ / (width_ + s);
  if (scale >= 1.0) return {s, 1.0};
  return {scale * scale * s, scale * scale};
}

const std::vector<std::string>& robustKernelNames() {
  static const std::vector<std::string> names{"none", "huber", "cauchy", "dcs"};
  return names;
}

std::shared_ptr<const RobustKernel> makeRobustKernel(const std::string& name, double width) {
  if (name == "huber") return std::make_shared<HuberKernel>(width);
  if (name == "cauchy") return std::make_shared<CauchyKernel>(width);
  if (name == "dcs") return std::make_shared<DcsKernel>(width);
  assert(name == "none");
  return nullptr;
}

}  // namespace slamnav::backend
