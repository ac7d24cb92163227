#include "PclOdometry.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/ndt.h>

namespace slamnav::bench {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

struct PclOdometry::Impl {
  std::string method;
  Cloud::Ptr previous;
  std::unique_ptr<pcl::Registration<pcl::PointXYZ, pcl::PointXYZ>> reg;
};

namespace {
Cloud::Ptr toPcl(const Eigen::Matrix3Xf& m) {
  Cloud::Ptr c(new Cloud);
  c->resize(std::size_t(m.cols()));
  for (Eigen::Index i = 0; i < m.cols(); ++i) (*c)[std::size_t(i)].getVector3fMap() = m.col(i);
  return c;
}
}  // namespace

PclOdometry::PclOdometry(const std::string& method) : impl_(std::make_unique<Impl>()) {
  impl_->method = method;
  if (method == "ndt") {
    auto ndt = std::make_unique<pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ>>();
    ndt->setResolution(1.0);
    ndt->setStepSize(0.1);
    ndt->setTransformationEpsilon(1e-4);
    ndt->setMaximumIterations(30);
    impl_->reg = std::move(ndt);
  } else if (method == "icp") {
    auto icp = std::make_unique<pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>>();
    icp->setMaxCorrespondenceDistance(1.0);
    icp->setMaximumIterations(30);
    icp->setTransformationEpsilon(1e-8);
    impl_->reg = std::move(icp);
  } else if (method == "gicp") {
    auto gicp = std::make_unique<pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>>();
    gicp->setMaxCorrespondenceDistance(1.0);
    gicp->setMaximumIterations(30);
    impl_->reg = std::move(gicp);
  } else {
    throw std::invalid_argument("PclOdometry: unknown method " + method);
  }
}

PclOdometry::~PclOdometry() = default;

Eigen::Isometry3d PclOdometry::update(const Eigen::Matrix3Xf& points) {
  Cloud::Ptr current = toPcl(points);
  if (impl_->previous) {
    impl_->reg->setInputSource(current);
    impl_->reg->setInputTarget(impl_->previous);
    Cloud aligned;
    // Constant-velocity guess, as our odometry gets.
    impl_->reg->align(aligned, last_delta_.matrix().cast<float>());
    last_converged_ = impl_->reg->hasConverged();
    Eigen::Isometry3d delta = last_delta_;
    if (last_converged_) delta.matrix() = impl_->reg->getFinalTransformation().cast<double>();
    T_odom_base_ = T_odom_base_ * delta;
    last_delta_ = delta;
  }
  impl_->previous = current;
  return T_odom_base_;
}

}  // namespace slamnav::bench
