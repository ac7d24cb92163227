#include "slamnav/odometry3d/Deskew.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <stdexcept>

namespace slamnav::odometry3d {

namespace {
using Vector6 = Eigen::Matrix<double, 6, 1>;
Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}
/// Left Jacobian of SO(3) (Barfoot eq. 7.77a) and its inverse (7.77b).
Eigen::Matrix3d leftJacobian(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a < 1e-9) return Eigen::Matrix3d::Identity() + 0.5 * skew(w);
  const Eigen::Vector3d n = w / a;
  return std::sin(a) / a * Eigen::Matrix3d::Identity() + (1 - std::sin(a) / a) * n * n.transpose() +
         (1 - std::cos(a)) / a * skew(n);
}
Eigen::Matrix3d leftJacobianInverse(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a < 1e-9) return Eigen::Matrix3d::Identity() - 0.5 * skew(w);
  const Eigen::Vector3d n = w / a;
  const double h = 0.5 * a, c = h / std::tan(h);
  return c * Eigen::Matrix3d::Identity() + (1 - c) * n * n.transpose() - h * skew(n);
}
Eigen::Isometry3d interpolate(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B, double s) {
  // Along the relative twist: exact for a constant velocity within the segment.
  return A * expSe3(s * logSe3(A.inverse() * B));
}
}  // namespace

Eigen::Isometry3d expSe3(const Vector6& xi) {
  const Eigen::Vector3d v = xi.head<3>(), w = xi.tail<3>();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const double a = w.norm();
  T.linear() = a < 1e-12 ? Eigen::Matrix3d::Identity() : Eigen::AngleAxisd(a, w / a).toRotationMatrix();
  T.translation() = leftJacobian(w) * v;
  return T;
}

Vector6 logSe3(const Eigen::Isometry3d& T) {
  const Eigen::AngleAxisd aa(T.rotation());
  const Eigen::Vector3d w = aa.angle() * aa.axis();
  Vector6 xi;
  xi.head<3>() = leftJacobianInverse(w) * T.translation();
  xi.tail<3>() = w;
  return xi;
}

SweepMotion SweepMotion::constantVelocity(const Eigen::Vector3d& v_mps, const Eigen::Vector3d& w_radps) {
  SweepMotion m;
  m.twist_ << v_mps, w_radps;
  return m;
}

SweepMotion SweepMotion::fromSamples(std::vector<double> t_s, std::vector<Eigen::Isometry3d> T_ref_t) {
  if (t_s.size() != T_ref_t.size() || t_s.empty())
    throw std::invalid_argument("SweepMotion::fromSamples: need as many poses as times, at least one");
  for (std::size_t i = 1; i < t_s.size(); ++i)
    if (!(t_s[i] > t_s[i - 1])) throw std::invalid_argument("SweepMotion::fromSamples: times must increase");
  SweepMotion m;
  m.samples_ = true;
  m.t_s_ = std::move(t_s);
  m.T_ = std::move(T_ref_t);
  return m;
}

Eigen::Isometry3d SweepMotion::at(double t) const {
  if (!samples_) return expSe3(t * twist_);
  const std::size_t n = t_s_.size();
  if (n == 1) return T_[0];
  // Segment [i, i+1] containing t (the first / last one outside: extrapolation).
  std::size_t i = 0;
  if (t >= t_s_[n - 1]) {
    i = n - 2;
  } else if (t > t_s_[0]) {
    i = static_cast<std::size_t>(std::upper_bound(t_s_.begin(), t_s_.end(), t) - t_s_.begin()) - 1;
  }
  const double s = (t - t_s_[i]) / (t_s_[i + 1] - t_s_[i]);
  return interpolate(T_[i], T_[i + 1], s);
}

Cloud3 deskew(const Cloud3& cloud, const SweepMotion& motion) { return deskew(cloud, motion, 0.0); }

Cloud3 deskew(const Cloud3& cloud, const SweepMotion& motion, double t_ref) {
  if (cloud.time_s.size() != cloud.size())
    throw std::invalid_argument("deskew: the cloud needs one time per point (" + std::to_string(cloud.time_s.size()) +
                                " times for " + std::to_string(cloud.size()) + " points)");
  Cloud3 out = cloud;
  if (cloud.empty()) {
    out.stamp_s = cloud.stamp_s + t_ref;
    return out;
  }
  const Eigen::Isometry3d T_inv_ref = t_ref == 0.0 ? Eigen::Isometry3d::Identity() : motion.at(t_ref).inverse();
  // Exact poses on a 0.5 ms grid over the sweep, first-order interpolation in
  // between (a VLP-16 gives every channel its own time: ~30k poses otherwise).
  // Error: (w dt / 2)^2 / 2 ~ 1e-7 rad at 1.5 rad/s, far below the range noise.
  const auto [lo_it, hi_it] = std::minmax_element(cloud.time_s.begin(), cloud.time_s.end());
  const double lo = *lo_it, hi = *hi_it, step = 5e-4;
  const int n = std::max(1, int(std::ceil((hi - lo) / step)));
  std::vector<Eigen::Matrix3f> Rg(std::size_t(n) + 1);
  std::vector<Eigen::Vector3f> tg(std::size_t(n) + 1), phig(std::size_t(n) + 1, Eigen::Vector3f::Zero());
  Eigen::Matrix3d R_prev = Eigen::Matrix3d::Identity();
  for (int k = 0; k <= n; ++k) {
    const Eigen::Isometry3d T = T_inv_ref * motion.at(lo + k * step);
    const Eigen::Matrix3d R = T.rotation();
    Rg[std::size_t(k)] = R.cast<float>();
    tg[std::size_t(k)] = T.translation().cast<float>();
    if (k > 0) {
      const Eigen::AngleAxisd aa(R_prev.transpose() * R);
      phig[std::size_t(k) - 1] = (aa.angle() * aa.axis()).cast<float>();
    }
    R_prev = R;
  }
  for (Eigen::Index i = 0; i < cloud.xyz.cols(); ++i) {
    const double u = (double(cloud.time_s[static_cast<std::size_t>(i)]) - lo) / step;
    const int k = std::clamp(int(u), 0, n - 1);
    const float s = float(u - k);
    const std::size_t kk = std::size_t(k);
    const Eigen::Vector3f p = cloud.xyz.col(i);
    // R_k Exp(s phi) p ~ R_k (p + s phi x p); t_k + s (t_k+1 - t_k).
    const Eigen::Vector3f q = p + s * phig[kk].cross(p);
    const Eigen::Vector3f tr = tg[kk] + s * (tg[kk + 1] - tg[kk]);
    out.xyz.col(i) = Rg[kk] * q + tr;
  }
  for (auto& t : out.time_s) t = 0.0f;  // every point now refers to the reference time
  out.stamp_s = cloud.stamp_s + t_ref;
  return out;
}

double sweepMidTime(const Cloud3& c) {
  if (c.time_s.empty()) return 0.0;
  const auto [lo, hi] = std::minmax_element(c.time_s.begin(), c.time_s.end());
  return 0.5 * (double(*lo) + double(*hi));
}

Cloud3 assignTimesByAzimuth(const Cloud3& cloud, double period_s, bool clockwise) {
  Cloud3 out = cloud;
  out.time_s.resize(cloud.size());
  if (cloud.empty()) return out;
  const double a0 = std::atan2(cloud.xyz(1, 0), cloud.xyz(0, 0));
  for (Eigen::Index i = 0; i < cloud.xyz.cols(); ++i) {
    double turned = std::atan2(cloud.xyz(1, i), cloud.xyz(0, i)) - a0;
    if (clockwise) turned = -turned;
    turned = std::fmod(turned + 4 * M_PI, 2 * M_PI);  // [0, 2 pi)
    out.time_s[static_cast<std::size_t>(i)] = static_cast<float>(-period_s + turned / (2 * M_PI) * period_s);
  }
  return out;
}

}  // namespace slamnav::odometry3d
