#include "slamnav/slam3d/KeyframeGraph3D.h"

#include "slamnav/backend/GnssFactor.h"
#include "slamnav/backend/PriorFactor.h"
#include "slamnav/backend/RelativePoseFactor.h"
#include "slamnav/imu/ImuFactor.h"
#include "slamnav/slam3d/EuclideanFactors.h"

namespace slamnav::slam3d {

using backend::Key;
using backend::Variable;

Key poseKey(std::size_t k) { return Key(k); }
Key velocityKey(std::size_t k) { return Key(k, 'v'); }
Key biasKey(std::size_t k) { return Key(k, 'b'); }

namespace {
/// RelativePoseFactor3's residual is (translation, 2*vec(q)) ~ (translation, rotation): same order as ours.
Eigen::VectorXd biasVector(const imu::ImuBias& b) {
  Eigen::VectorXd v(6);
  v << b.gyro_radps, b.accel_mps2;
  return v;
}
}  // namespace

KeyframeGraph3D::KeyframeGraph3D(const KeyframeGraph3DParams& p) : p_(p), opt_(p.incremental) {}
KeyframeGraph3D::~KeyframeGraph3D() = default;

std::size_t KeyframeGraph3D::addKeyframe(double stamp_s, const Eigen::Isometry3d& T_map_base_guess,
                                         const Eigen::Isometry3d& T_prev_this, const Matrix6d& information,
                                         const std::optional<imu::PreintegratedImu>& imu,
                                         const Eigen::Vector3d& v_map_guess, const imu::ImuBias& bias0) {
  const std::size_t k = stamps_.size();
  const Eigen::Quaterniond q(T_map_base_guess.linear());
  const bool first = k == 0;
  const bool tilt_free = first && p_.imu_factors && p_.first_tilt_sigma_rad > 0;
  opt_.addVariable(Variable::makeSe3(poseKey(k), T_map_base_guess.translation(), q.normalized(), first && !tilt_free));
  if (tilt_free) {
    Matrix6d w = Matrix6d::Identity() * 1e8;  // translation and yaw: the gauge
    w(3, 3) = w(4, 4) = 1.0 / (p_.first_tilt_sigma_rad * p_.first_tilt_sigma_rad);
    opt_.addFactor(std::make_shared<backend::PriorFactor3>(poseKey(k), T_map_base_guess.translation(), q.normalized(), w));
  }
  stamps_.push_back(stamp_s);
  ++counts_.keyframes;
  if (!first) {
    opt_.addFactor(std::make_shared<backend::RelativePoseFactor3>(
        poseKey(k - 1), poseKey(k), T_prev_this.translation(), Eigen::Quaterniond(T_prev_this.linear()).normalized(),
        information, backend::FactorRole::Odometry));
    ++counts_.odometry;
  }
  if (p_.imu_factors) {
    const Eigen::VectorXd b_guess = first ? biasVector(bias0) : value(biasKey(k - 1)).vec;
    opt_.addVariable(Variable::makeEuclidean(velocityKey(k), v_map_guess));
    opt_.addVariable(Variable::makeEuclidean(biasKey(k), b_guess));
    const double sv = first ? p_.first_velocity_sigma_mps : p_.velocity_prior_sigma_mps;
    opt_.addFactor(std::make_shared<VectorPriorFactor>(velocityKey(k), v_map_guess,
                                                       Eigen::Matrix3d::Identity() / (sv * sv)));
    if (first) {
      Eigen::VectorXd w(6);
      w << Eigen::Vector3d::Constant(1.0 / (p_.gyro_bias_sigma_radps * p_.gyro_bias_sigma_radps)),
          Eigen::Vector3d::Constant(1.0 / (p_.accel_bias_sigma_mps2 * p_.accel_bias_sigma_mps2));
      opt_.addFactor(std::make_shared<VectorPriorFactor>(biasKey(k), biasVector(bias0), w.asDiagonal().toDenseMatrix()));
    } else {
      const double dt = std::max(1e-3, stamp_s - stamps_[k - 1]);
      Eigen::VectorXd w(6);
      w << Eigen::Vector3d::Constant(1.0 / (p_.noise.gyro_bias_random_walk * p_.noise.gyro_bias_random_walk * dt)),
          Eigen::Vector3d::Constant(1.0 / (p_.noise.accel_bias_random_walk * p_.noise.accel_bias_random_walk * dt));
      opt_.addFactor(
          std::make_shared<VectorBetweenFactor>(biasKey(k - 1), biasKey(k), w.asDiagonal().toDenseMatrix()));
      if (imu && imu->dt_s > 0) {
        imu::ImuFactorKeys keys{poseKey(k - 1), velocityKey(k - 1), biasKey(k - 1),
                                poseKey(k),     velocityKey(k),     biasKey(k)};
        opt_.addFactor(std::make_shared<imu::ImuFactor>(keys, *imu, p_.noise, p_.gravity_mps2, imu_lever_));
        ++counts_.imu;
      }
    }
  }
  final_.reset();
  return k;
}

void KeyframeGraph3D::addGnss(std::size_t k, const Eigen::Vector3d& p_map_antenna, const Eigen::Matrix3d& information,
                              const Eigen::Vector3d& lever_base, std::shared_ptr<const backend::RobustKernel> kernel) {
  opt_.addFactor(std::make_shared<backend::GnssFactor>(poseKey(k), backend::VariableKind::Se3, p_map_antenna,
                                                       lever_base, information),
                 std::move(kernel));
  ++counts_.gnss;
  final_.reset();
}

void KeyframeGraph3D::addLoop(std::size_t i, std::size_t j, const Eigen::Isometry3d& T_i_j,
                              const Matrix6d& information, std::shared_ptr<const backend::RobustKernel> kernel) {
  opt_.addFactor(std::make_shared<backend::RelativePoseFactor3>(poseKey(i), poseKey(j), T_i_j.translation(),
                                                                Eigen::Quaterniond(T_i_j.linear()).normalized(),
                                                                information, backend::FactorRole::LoopClosure),
                 std::move(kernel));
  ++counts_.loops;
  final_.reset();
}

void KeyframeGraph3D::addPlanarOdometry(std::size_t i, std::size_t j, const Eigen::Vector2d& t_i_j,
                                        const Eigen::Matrix2d& information) {
  Matrix6d info = Matrix6d::Identity() * 1e-6;  // z and rotation free (the graph wants positive definite)
  info.topLeftCorner<2, 2>() = information;
  opt_.addFactor(std::make_shared<backend::RelativePoseFactor3>(poseKey(i), poseKey(j),
                                                                Eigen::Vector3d(t_i_j.x(), t_i_j.y(), 0.0),
                                                                Eigen::Quaterniond::Identity(), info,
                                                                backend::FactorRole::Odometry));
  ++counts_.wheel;
  final_.reset();
}

backend::UpdateResult KeyframeGraph3D::update() {
  final_.reset();
  return opt_.update();
}

backend::OptimizeResult KeyframeGraph3D::finalSolve(const backend::OptimizerParams& p) {
  backend::PoseGraph g = opt_.graph();
  backend::OptimizeResult r = backend::optimize(g, p);
  if (!r.values.empty()) g.setValues(r.values);
  final_ = std::move(g);
  return r;
}

const backend::PoseGraph& KeyframeGraph3D::graph() const { return final_ ? *final_ : opt_.graph(); }

const Variable& KeyframeGraph3D::value(Key key) const { return graph().variable(key); }

Eigen::Isometry3d KeyframeGraph3D::pose(std::size_t k) const {
  const Variable& v = value(poseKey(k));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = v.q.normalized().toRotationMatrix();
  T.translation() = v.t;
  return T;
}

Eigen::Vector3d KeyframeGraph3D::velocity(std::size_t k) const {
  return p_.imu_factors ? Eigen::Vector3d(value(velocityKey(k)).vec) : Eigen::Vector3d::Zero();
}

imu::ImuBias KeyframeGraph3D::bias(std::size_t k) const {
  imu::ImuBias b;
  if (!p_.imu_factors) return b;
  const Eigen::VectorXd& v = value(biasKey(k)).vec;
  b.gyro_radps = v.head<3>();
  b.accel_mps2 = v.tail<3>();
  return b;
}

std::optional<Matrix6d> KeyframeGraph3D::marginal(std::size_t k) {
  const auto m = opt_.marginalCovariance({poseKey(k)});
  if (!m) return std::nullopt;
  return Matrix6d(m->block(0));
}

}  // namespace slamnav::slam3d
