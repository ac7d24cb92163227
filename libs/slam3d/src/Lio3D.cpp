#include "slamnav/slam3d/Lio3D.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "slamnav/backend/RobustKernel.h"
#include "slamnav/common/ThreadCpuClock.h"
#include "slamnav/odometry3d/Deskew.h"
#include "slamnav/odometry3d/Preprocess3D.h"
#include "slamnav/odometry3d/Target3D.h"
#include "slamnav/odometry3d/VoxelFilter.h"
#include "slamnav/slam3d/EdgeInformation.h"
#include "slamnav/slam3d/GnssAlignment.h"

namespace slamnav::slam3d {

using odometry3d::Cloud3;

namespace {
constexpr std::size_t kMaxWarnings = 50;
constexpr double kVelocityWindowS = 0.3;

KeyframeGraph3DParams graphParams(const Lio3DConfig& c) {
  KeyframeGraph3DParams g;
  g.incremental = c.incremental;
  g.imu_factors = c.lio.use_imu && c.lio.imu_factors;
  g.noise = c.imu_noise;
  g.gravity_mps2 = c.imu.gravity_mps2;
  return g;
}

}  // namespace

double Lio3DStats::sweepSecondsQuantile(double q) const {
  std::uint64_t n = 0;
  for (auto c : sweep_ms_histogram) n += c;
  if (n == 0) return 0.0;
  const double want = q * double(n);
  std::uint64_t acc = 0;
  for (std::size_t i = 0; i < sweep_ms_histogram.size(); ++i) {
    acc += sweep_ms_histogram[i];
    if (double(acc) >= want) return (double(i) + 1.0) / 2000.0;  // upper edge of the bin
  }
  return sweep_seconds_max;
}

Lio3D::Lio3D(const Lio3DConfig& cfg)
    : cfg_(cfg),
      odo_(cfg.odometry),
      loop_matcher_(odometry3d::makeRegistration3D(cfg.loop_matcher)),
      selector_(cfg.keyframes),
      graph_(std::make_unique<KeyframeGraph3D>(graphParams(cfg))),
      imu_(cfg.imu.max_sample_gap_s, cfg.lio.imu_tolerance_s),
      velocity_(ImuVelocityFilterParams{cfg.lio.velocity_position_sigma_m, cfg.lio.unmodelled_accel_density, 0.05}),
      wheel_(cfg.wheel.max_gap_s),
      kf_clouds_(std::size_t(cfg.lio.keyframe_clouds_in_memory)) {}

Lio3D::~Lio3D() = default;

void Lio3D::warn(const std::string& w) {
  if (stats_.warnings.size() < kMaxWarnings) stats_.warnings.push_back(w);
}

std::optional<std::string> Lio3D::addImu(const imu::ImuSample& s, const Eigen::Vector3d& lever_base) {
  if (!cfg_.lio.use_imu) return std::nullopt;
  if (lever_base != imu_lever_) {
    imu_lever_ = lever_base;
    graph_->setImuLever(lever_base);
  }
  auto problem = imu_.add(s);
  if (problem) warn(*problem);
  drain(false);
  return problem;
}

void Lio3D::addGnss(double stamp_s, const Eigen::Vector3d& enu, const Eigen::Vector3d& sigma_m,
                    const Eigen::Vector3d& lever_base) {
  if (!cfg_.lio.use_gnss) return;
  ++stats_.gnss_fixes;
  lever_ = lever_base;
  fixes_.push_back({stamp_s, enu, sigma_m});
  while (fixes_.size() > 2 && fixes_[1].stamp_s < stamp_s - 5.0) fixes_.pop_front();
  processGnss();
}

void Lio3D::addWheelOdometry(double stamp_s, const common::Pose2& odometry) {
  if (!cfg_.lio.use_wheel_odometry) return;
  ++stats_.wheel_readings;
  if (auto problem = wheel_.add(stamp_s, odometry)) warn(*problem);
}

void Lio3D::initialize(double stamp_s) {
  initialized_ = true;
  if (!cfg_.lio.use_imu || imu_.empty()) {
    stats_.static_init = cfg_.lio.use_imu ? "no imu samples" : "imu off";
    return;
  }
  const double t0 = imu_.firstStamp();
  const auto samples = imu_.samplesBetween(t0, std::min(stamp_s, t0 + cfg_.lio.init_static_s));
  const imu::StaticInitResult r = imu::initializeStatic(samples, cfg_.imu_static, cfg_.imu.gravity_mps2);
  stats_.static_init = imu::toString(r.status);
  if (r.status == imu::StaticInitStatus::Ok || r.status == imu::StaticInitStatus::BiasNotConverged) {
    T_map_odom0_.linear() = r.R_w_b;  // roll/pitch from gravity, yaw 0
    R_odom_map_ = r.R_w_b.transpose();
    if (r.status == imu::StaticInitStatus::Ok) bias_.gyro_radps = r.gyro_bias_radps;
    // The vehicle stood: the IMU velocity filter starts at rest at the IMU's position now.
    if (cfg_.lio.imu_translation) velocity_.reset(prev_T_odom_base_ * imu_lever_, Eigen::Vector3d::Zero(), 0.05);
  }
  if (r.status != imu::StaticInitStatus::Ok)
    warn("IMU static initialisation: " + stats_.static_init + " (gyro bias left at 0" +
         std::string(r.status == imu::StaticInitStatus::BiasNotConverged ? ", gravity direction used)" : ", level start)"));
}

odometry3d::SweepMotion Lio3D::sweepMotion(const Cloud3& c) {
  const auto [tmin_it, tmax_it] = std::minmax_element(c.time_s.begin(), c.time_s.end());
  const double t0 = c.stamp_s + *tmin_it, t1 = c.stamp_s + *tmax_it;
  const Eigen::Vector3d v_base = prev_T_odom_base_.linear().transpose() * v_odom_;
  if (cfg_.lio.use_imu && imu_.covers(t0, t1)) {
    ++stats_.imu_deskewed;
    constexpr int kSteps = 10;
    std::vector<double> rel, abs;
    for (int i = 0; i <= kSteps; ++i) {
      rel.push_back(*tmin_it + (*tmax_it - *tmin_it) * i / kSteps);
      abs.push_back(c.stamp_s + rel.back());
    }
    if (rel.back() <= rel.front()) return odometry3d::SweepMotion::constantVelocity(v_base, w_base_);
    const auto R = imu_.rotationsAt(c.stamp_s, abs, bias_.gyro_radps);
    std::vector<Eigen::Isometry3d> T(R.size(), Eigen::Isometry3d::Identity());
    for (std::size_t i = 0; i < R.size(); ++i) {
      T[i].linear() = R[i];
      T[i].translation() = v_base * rel[i];
    }
    return odometry3d::SweepMotion::fromSamples(rel, T);
  }
  ++stats_.imu_fallback;
  return odometry3d::SweepMotion::constantVelocity(v_base, w_base_);
}

Matrix6d Lio3D::odometryInformation(const Matrix6d& info, const Eigen::Matrix3d& R_prev_this) const {
  Matrix6d out = edgeInformation(info, cfg_.lio.odometry_information_scale, cfg_.lio.odometry_sigma_translation_m,
                                 cfg_.lio.odometry_sigma_rotation_rad);
  // What the front end kept at its prediction was not measured: free along it (the IMU and wheel
  // factors carry it), not pinned by the sigma floor.
  out = replaceDegenerateDirections(out, edge_degenerate_basis_, edge_degenerate_dims_, edge_rms_radius_m_,
                                    cfg_.lio.degenerate_sigma_m);
  return informationInEdgeFrame(out, R_prev_this);
}

void Lio3D::addSweep(const Cloud3& sweep) {
  pending_.push_back(sweep);
  drain(false);
}

void Lio3D::drain(bool all) {
  // A sweep is stamped at its first point: the IMU samples during it arrive after it (time order),
  // so it waits until they are in, the next sweep arrived (the IMU is silent) or the end.
  while (!pending_.empty()) {
    const Cloud3& c = pending_.front();
    const double end = c.stamp_s + (c.hasTime() ? *std::max_element(c.time_s.begin(), c.time_s.end()) : 0.0);
    const bool imu_in = !cfg_.lio.use_imu || (!imu_.empty() && imu_.lastStamp() >= end);
    if (!(all || imu_in || pending_.size() > 1)) break;
    const Cloud3 sweep = std::move(pending_.front());
    pending_.pop_front();
    processSweep(sweep);
  }
}

SweepResult Lio3D::processSweep(const Cloud3& sweep) {
  const auto t_start = std::chrono::steady_clock::now();
  const double cpu_start = common::threadCpuSeconds();
  ++stats_.sweeps;
  const double stamp = sweep.stamp_s;
  if (!first_sweep_s_) first_sweep_s_ = stamp;
  // Static initialisation once the IMU has init_static_s of samples (the first keyframe waits for it,
  // so the map frame is gravity-aligned); without IMU data for that long, start level.
  if (!initialized_ && (!cfg_.lio.use_imu || stamp - *first_sweep_s_ >= cfg_.lio.init_static_s + 1.0 ||
                        (!imu_.empty() && stamp - imu_.firstStamp() >= cfg_.lio.init_static_s)))
    initialize(stamp);

  // Deskew (IMU rotation + velocity, or constant velocity) to the reference time t_ref: the
  // sweep's middle (or its start); the pipeline's poses stay at the sweep stamp (its start):
  // T(stamp) = T(stamp + t_ref) * motion(t_ref)^-1.
  auto& stage = stats_.stage_cpu_s;
  common::CpuLaps laps;
  Cloud3 deskewed = sweep;
  double t_ref = 0.0;
  Eigen::Isometry3d M_ref = Eigen::Isometry3d::Identity();  // T_stamp_base(t_ref)
  if (sweep.hasTime() && prev_stamp_s_) {
    const odometry3d::SweepMotion motion = sweepMotion(sweep);
    if (cfg_.lio.register_at == "mid") {
      t_ref = odometry3d::sweepMidTime(sweep);
      M_ref = motion.at(t_ref);
      deskewed = odometry3d::deskew(sweep, motion, t_ref);
    } else {
      deskewed = odometry3d::deskew(sweep, motion);
    }
  }
  laps.lap(stage.deskew);
  Cloud3 cloud = odometry3d::preprocess(deskewed, cfg_.preprocess);
  cloud.stamp_s = stamp + t_ref;
  laps.lap(stage.preprocess);

  // Prediction: constant velocity, the rotation from the gyro and the translation from the wheels
  // when they cover the interval.
  Eigen::Isometry3d pred = odo_.predictConstantVelocity(stamp + t_ref) * M_ref.inverse();
  Matrix6d prior = Matrix6d::Zero();
  bool imu_translated = false;  // this sweep's translation predicted by the IMU velocity filter
  if (prev_stamp_s_ && cfg_.lio.use_imu && imu_.covers(*prev_stamp_s_, stamp)) {
    const double dt = stamp - *prev_stamp_s_;
    const Eigen::Matrix3d dR = imu_.rotationsAt(*prev_stamp_s_, {stamp}, bias_.gyro_radps).front();
    pred.linear() = prev_T_odom_base_.linear() * dR;
    const double s2 = cfg_.imu_noise.gyro_noise_density * cfg_.imu_noise.gyro_noise_density * dt +
                      std::pow(1e-3 * dt, 2) + 1e-8;
    // Before the static initialisation the gyro bias is unknown: no prior pinning it into the pose.
    if (cfg_.lio.prior_rotation_scale > 0 && initialized_)
      prior.bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * (cfg_.lio.prior_rotation_scale / s2);
    ++stats_.imu_predicted;
    // Translation: IMU dead reckoning from the filtered velocity (gravity from the static start).
    if (velocity_.active()) {
      const imu::PreintegratedImu pre = imu_.preintegrate(*prev_stamp_s_, stamp, cfg_.imu_noise, bias_);
      const Eigen::Vector3d g_odom = R_odom_map_ * Eigen::Vector3d(0.0, 0.0, -cfg_.imu.gravity_mps2);
      const Eigen::Vector3d p_imu =
          velocity_.predict(prev_T_odom_base_.linear(), pre, g_odom, cfg_.imu_noise.accel_noise_density);
      pred.translation() = p_imu - pred.linear() * imu_lever_;
      ++stats_.imu_translation_predicted;
      imu_translated = true;
    }
  } else if (velocity_.active()) {
    velocity_.deactivate();  // an IMU gap: constant velocity from here on
    warn("IMU gap at " + std::to_string(stamp) + " s: the IMU velocity filter stops (constant-velocity prediction)");
  }
  bool wheel_predicted = false;
  if (prev_stamp_s_ && cfg_.lio.use_wheel_odometry && cfg_.wheel.prediction) {
    if (const auto inc = wheel_.increment(*prev_stamp_s_, stamp)) {
      const Eigen::Vector3d p_wheel = prev_T_odom_base_ * Eigen::Vector3d(inc->x, inc->y, 0.0);
      if (imu_translated) {
        // With the IMU filter running: the wheels are a planar measurement of this sweep's position
        // (std a fraction of the distance, as their factors), fused with the IMU's dead reckoning.
        const double d = std::hypot(inc->x, inc->y);
        const double sx = std::max(cfg_.wheel.sigma_min_m, cfg_.wheel.sigma_distance_fraction * d);
        const double sy = std::max(cfg_.wheel.sigma_min_m, cfg_.wheel.sigma_lateral_fraction * d);
        const Eigen::Matrix3d R0 = prev_T_odom_base_.linear();
        const Eigen::Matrix3d cov = R0 * Eigen::Vector3d(sx * sx, sy * sy, 0.0).asDiagonal() * R0.transpose();
        velocity_.correctWithCovariance(p_wheel + pred.linear() * imu_lever_, Eigen::Matrix3Xd(R0.col(2)), cov);
        pred.translation() = velocity_.position() - pred.linear() * imu_lever_;
      } else {
        pred.translation() = p_wheel;
        wheel_predicted = true;
      }
      ++stats_.wheel_predicted;
    }
  }
  const Eigen::Matrix3d R_guess = (pred * M_ref).linear();
  const odometry3d::Registration3DResult r = odo_.update(cloud, pred * M_ref, prior);
  laps.lap(stage.registration);
  const bool first = !prev_stamp_s_;
  const bool registered = r.converged || first;
  if (!registered) ++stats_.registration_failures;
  ++stats_.terminations[r.termination];
  if (r.degenerate) ++stats_.degenerate;
  const Eigen::Isometry3d T = r.T_target_source * M_ref.inverse();
  if (registered && !first) last_information_ = r.information;
  SweepDegeneracy deg;
  deg.stamp_s = stamp;
  deg.registered = registered;
  deg.dims = r.degenerate_dims;
  const double rms_radius =
      cloud.empty() ? 1.0 : std::sqrt(double(cloud.xyz.colwise().squaredNorm().sum()) / double(cloud.size()));
  if (!first) {
    Eigen::Matrix<double, 6, 1> sc;
    sc << 1, 1, 1, Eigen::Vector3d::Constant(std::max(rms_radius, 1e-3));  // information in scaled coordinates
    const Eigen::SelfAdjointEigenSolver<Matrix6d> es(Matrix6d(sc.asDiagonal().inverse() * r.information *
                                                              sc.asDiagonal().inverse()));
    if (es.info() == Eigen::Success && es.eigenvalues()(5) > 0) {
      deg.eigen_ratio = es.eigenvalues()(0) / es.eigenvalues()(5);
      deg.weakest = es.eigenvectors().col(0);
    }
  }
  if (r.degenerate_dims > 0) deg.weakest = r.degenerate_basis.col(0);
  degeneracy_.push_back(deg);
  if (registered && !first && r.degenerate_dims > edge_degenerate_dims_) {
    edge_degenerate_dims_ = r.degenerate_dims;
    edge_degenerate_basis_ = r.degenerate_basis;
    edge_rms_radius_m_ = rms_radius;
  }

  // Velocity over a window of sweeps: a per-sweep difference carries the registration jitter into
  // the next deskew, which feeds it back (an oscillation that grows).
  history_.push_back({stamp, T});
  while (history_.size() > 2 && history_.back().first - history_[1].first >= kVelocityWindowS) history_.pop_front();
  if (history_.size() >= 2 && history_.back().first > history_.front().first) {
    const auto& [t0, T0] = history_.front();
    const double dt = stamp - t0;
    const Eigen::Isometry3d d = T0.inverse() * T;
    v_odom_ = (T.translation() - T0.translation()) / dt;
    const Eigen::AngleAxisd aa(d.linear());
    w_base_ = aa.angle() / dt * aa.axis();
  }
  // The IMU velocity filter: corrected by the registered position along what the registration
  // measured (along its degenerate directions the pose is the IMU's own prediction, no information;
  // with a wheel prediction there, the wheels measured it). Its velocity then serves the deskew,
  // the keyframe selector and the graph's velocity guess.
  if (velocity_.active()) {
    if (registered && !first) {
      Eigen::Matrix3Xd unobserved(3, 0);
      if (!wheel_predicted && r.degenerate_dims > 0) {
        unobserved.resize(3, r.degenerate_dims);
        for (int i = 0; i < r.degenerate_dims; ++i) unobserved.col(i) = R_guess * r.degenerate_basis.col(i).head<3>();
      }
      // The registration's translation covariance (its Hessian / residual variance), odom axes.
      const Matrix6d info = r.information + Matrix6d::Identity() * 1e-9;
      const Eigen::Matrix3d cov_t = info.ldlt().solve(Matrix6d::Identity()).topLeftCorner<3, 3>();
      velocity_.correct(T * imu_lever_, unobserved, R_guess * cov_t * R_guess.transpose());
    }
    v_odom_ = velocity_.velocity() - T.linear() * w_base_.cross(imu_lever_);
  }
  prev_stamp_s_ = stamp;
  prev_T_odom_base_ = T;
  stats_.max_local_map_points = std::max(stats_.max_local_map_points, odo_.localMapSize());

  SweepResult out;
  out.registered = registered;
  if (!initialized_) {  // before the first keyframe: tied to it once it exists
    before_first_kf_.push_back({stamp, T});
    out.T_map_base = T;
  } else {
    if (selector_.decide(stamp, T, v_odom_.norm())) {
      laps.lap(stage.other);
      addKeyframe(t_ref != 0.0 ? odometry3d::transformCloud(cloud, M_ref) : cloud, T, stamp);
      out.keyframe = true;
      laps.restart();  // addKeyframe timed its own stages
    }
    const std::size_t kf = kf_T_odom_.size() - 1;
    if (kf == 0 && !before_first_kf_.empty()) {
      for (const auto& [t, Tb] : before_first_kf_) sweeps_.push_back({t, 0, kf_T_odom_[0].inverse() * Tb});
      before_first_kf_.clear();
    }
    sweeps_.push_back({stamp, kf, kf_T_odom_[kf].inverse() * T});
    out.T_map_base = graph_->pose(kf) * sweeps_.back().T_kf_base;
  }
  out.local_map_points = odo_.localMapSize();
  laps.lap(stage.other);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  out.cpu_seconds = common::threadCpuSeconds() - cpu_start;
  stats_.sweep_seconds_sum += out.seconds;
  stats_.sweep_cpu_seconds_sum += out.cpu_seconds;
  stats_.sweep_seconds_max = std::max(stats_.sweep_seconds_max, out.seconds);
  ++stats_.sweep_ms_histogram[std::min<std::size_t>(stats_.sweep_ms_histogram.size() - 1,
                                                     std::size_t(out.cpu_seconds * 2000.0))];
  imu_.dropBefore(stamp - 2.0 * std::max(1.0, cfg_.keyframes.max_interval_s));
  wheel_.dropBefore(stamp - 2.0 * std::max(1.0, cfg_.keyframes.max_interval_s));
  return out;
}

void Lio3D::addKeyframe(const Cloud3& cloud, const Eigen::Isometry3d& T_odom_base, double stamp_s) {
  const double cpu0 = common::threadCpuSeconds();
  const std::size_t k = kf_T_odom_.size();
  std::optional<imu::PreintegratedImu> pre;
  Eigen::Isometry3d guess = T_map_odom0_ * T_odom_base, rel = Eigen::Isometry3d::Identity();
  Matrix6d info = Matrix6d::Identity();
  // The velocity variables are the IMU point's: v_base + R (omega x lever).
  const Eigen::Vector3d v_lever_odom = T_odom_base.linear() * w_base_.cross(imu_lever_);
  Eigen::Vector3d v_map = T_map_odom0_.linear() * (v_odom_ + v_lever_odom);
  if (k > 0) {
    rel = kf_T_odom_[k - 1].inverse() * T_odom_base;
    const Eigen::Isometry3d prev_map = graph_->pose(k - 1);
    guess = prev_map * rel;
    v_map = prev_map.linear() * kf_T_odom_[k - 1].linear().transpose() * (v_odom_ + v_lever_odom);
    // Odometry edge information: the registration's, clamped (it sizes a scan-to-map match, not the
    // drift between keyframes, so a cap keeps the graph from trusting it absolutely).
    info = odometryInformation(last_information_, rel.linear());
    const double t_prev = graph_->stamp(k - 1);
    if (graph_->size() > 0 && cfg_.lio.use_imu && cfg_.lio.imu_factors && imu_.covers(t_prev, stamp_s))
      pre = imu_.preintegrate(t_prev, stamp_s, cfg_.imu_noise, graph_->bias(k - 1));
  }
  graph_->addKeyframe(stamp_s, guess, rel, info, pre, v_map, bias_);
  if (k > 0) {
    const bool degenerate = edge_degenerate_dims_ > 0;
    if (degenerate) ++stats_.degenerate_edges;
    const std::string& mode = cfg_.wheel.factors;
    if (cfg_.lio.use_wheel_odometry && (mode == "always" || (mode == "degenerate" && degenerate))) {
      if (const auto inc = wheel_.increment(graph_->stamp(k - 1), stamp_s)) {
        const double d = std::hypot(inc->x, inc->y);
        const double sx = std::max(cfg_.wheel.sigma_min_m, cfg_.wheel.sigma_distance_fraction * d);
        const double sy = std::max(cfg_.wheel.sigma_min_m, cfg_.wheel.sigma_lateral_fraction * d);
        graph_->addPlanarOdometry(k - 1, k, Eigen::Vector2d(inc->x, inc->y),
                                  Eigen::Vector2d(1.0 / (sx * sx), 1.0 / (sy * sy)).asDiagonal());
        ++stats_.wheel_factors;
      }
    }
  }
  edge_degenerate_dims_ = 0;
  kf_T_odom_.push_back(T_odom_base);
  // Compact: xyz only (the loop verification and the maps need nothing else), optionally thinner;
  // older ones spilled to the store's file.
  Eigen::Matrix3Xf kept =
      cfg_.lio.keyframe_voxel_m > 0 ? odometry3d::voxelDownsample(cloud, cfg_.lio.keyframe_voxel_m).xyz : cloud.xyz;
  stats_.keyframe_cloud_points += std::size_t(kept.cols());
  kf_clouds_.add(std::move(kept));
  ++stats_.keyframes;
  if (cfg_.lio.use_gnss) gnss_pending_.push_back(k);
  processGnss();
  graph_->update();
  if (cfg_.lio.use_imu && cfg_.lio.imu_factors) {
    // The bias and the gravity direction the graph estimated together (its tilt of the map frame):
    // the front end's IMU prediction uses both, or a bias absorbed into the static start's tilt
    // would be subtracted twice.
    bias_ = graph_->bias(k);
    R_odom_map_ = (graph_->pose(k).linear() * T_odom_base.linear().transpose()).transpose();
  }
  stats_.stage_cpu_s.keyframe += common::threadCpuSeconds() - cpu0;
  if (cfg_.lio.loop_closure && k > 0 && k >= last_loop_kf_ + std::size_t(cfg_.loop.every_keyframes)) searchLoop(k);
}

void Lio3D::processGnss() {
  // Each pending keyframe gets the fix interpolated at its stamp once a fix after it arrived.
  while (!gnss_pending_.empty() && fixes_.size() >= 2) {
    const std::size_t k = gnss_pending_.front();
    const double t = graph_->stamp(k);
    if (fixes_.back().stamp_s < t) break;
    gnss_pending_.pop_front();
    const Fix* a = nullptr;
    const Fix* b = nullptr;
    for (std::size_t i = 0; i + 1 < fixes_.size(); ++i)
      if (fixes_[i].stamp_s <= t && fixes_[i + 1].stamp_s >= t) {
        a = &fixes_[i];
        b = &fixes_[i + 1];
      }
    if (!a || b->stamp_s - a->stamp_s > 1.5) continue;
    if (t - last_gnss_factor_s_ < cfg_.gnss.min_interval_s) continue;
    const double u = b->stamp_s > a->stamp_s ? (t - a->stamp_s) / (b->stamp_s - a->stamp_s) : 0.0;
    Fix f{t, (1 - u) * a->enu + u * b->enu, a->sigma.cwiseMax(b->sigma)};
    const Eigen::Vector3d lever = lever_;
    if (!T_map_enu_) {
      gnss_unaligned_.push_back({k, f});
      std::vector<Eigen::Vector3d> enu, map;
      double length = 0;
      for (std::size_t i = 0; i < gnss_unaligned_.size(); ++i) {
        enu.push_back(gnss_unaligned_[i].second.enu);
        map.push_back(graph_->pose(gnss_unaligned_[i].first) * lever);
        if (i > 0) length += (map[i] - map[i - 1]).norm();
      }
      if (length < cfg_.gnss.align_min_distance_m || double(enu.size()) < cfg_.gnss.align_min_fixes) continue;
      T_map_enu_ = fitYawTranslation(enu, map);
      if (!T_map_enu_) continue;
      stats_.gnss_aligned = true;
      for (const auto& [kk, ff] : gnss_unaligned_) {
        const Eigen::Vector3d s = ff.sigma;
        graph_->addGnss(kk, *T_map_enu_ * ff.enu, Eigen::Vector3d(s.cwiseProduct(s).cwiseInverse()).asDiagonal(),
                        lever, backend::makeRobustKernel(cfg_.gnss.kernel, cfg_.gnss.kernel_width));
        ++stats_.gnss_factors;
      }
      gnss_unaligned_.clear();
      last_gnss_factor_s_ = t;
      continue;
    }
    const Eigen::Vector3d p_map = *T_map_enu_ * f.enu;
    const Eigen::Vector3d predicted = graph_->pose(k) * lever;
    Eigen::Matrix3d cov = f.sigma.cwiseProduct(f.sigma).asDiagonal();
    if (const auto m = graph_->marginal(k)) cov += m->topLeftCorner<3, 3>();
    if (mahalanobis2(p_map - predicted, cov) > cfg_.gnss.gate_chi2) {
      ++stats_.gnss_gated;
      continue;
    }
    graph_->addGnss(k, p_map, Eigen::Matrix3d(f.sigma.cwiseProduct(f.sigma).cwiseInverse().asDiagonal()), lever,
                    backend::makeRobustKernel(cfg_.gnss.kernel, cfg_.gnss.kernel_width));
    ++stats_.gnss_factors;
    last_gnss_factor_s_ = t;
  }
}

void Lio3D::searchLoop(std::size_t k) {
  last_loop_kf_ = k;
  ++stats_.loop_searches;
  auto& stage = stats_.stage_cpu_s;
  common::CpuLaps laps;
  const Eigen::Isometry3d Tk = graph_->pose(k);
  double radius = cfg_.loop.search_radius_m;
  if (const auto m = graph_->marginal(k)) radius += 3.0 * std::sqrt(std::max(0.0, m->topLeftCorner<3, 3>().trace()));
  std::optional<std::size_t> best;
  double best_d = 1e18;
  for (std::size_t j = 0; j < k; ++j) {
    if (graph_->stamp(k) - graph_->stamp(j) < cfg_.loop.min_separation_s) continue;
    const double d = (graph_->pose(j).translation() - Tk.translation()).norm();
    if (d < radius && d < best_d) {
      best_d = d;
      best = j;
    }
  }
  if (!best) {
    laps.lap(stage.loop_search);
    return;
  }
  laps.lap(stage.loop_search);
  ++stats_.loop_candidates;
  // Submap of the candidate's neighbours in the candidate's frame; a candidate near the last one's
  // centre reuses that submap (a revisit matches consecutive candidates: one build, not one each).
  std::size_t j = *best;
  const std::size_t reuse = std::size_t(cfg_.loop.submap_reuse_keyframes);
  const std::size_t off = j > loop_submap_centre_ ? j - loop_submap_centre_ : loop_submap_centre_ - j;
  if (loop_submap_ && reuse > 0 && off <= reuse) {
    j = loop_submap_centre_;
  } else {
    const Eigen::Isometry3d Tj_inv = graph_->pose(j).inverse();
    const int n = cfg_.loop.submap_keyframes;
    loop_submap_.emplace(cfg_.odometry.local_map.target);
    loop_submap_centre_ = j;
    for (long i = std::max<long>(0, long(j) - n); i <= std::min<long>(long(k) - 1, long(j) + n); ++i) {
      if (graph_->stamp(k) - graph_->stamp(std::size_t(i)) < cfg_.loop.min_separation_s) continue;
      const Eigen::Isometry3f T = (Tj_inv * graph_->pose(std::size_t(i))).cast<float>();
      loop_submap_->insert((T * kf_clouds_.get(std::size_t(i)).colwise().homogeneous()).topRows<3>());
    }
  }
  const Eigen::Isometry3d guess = graph_->pose(j).inverse() * Tk;
  Cloud3 query;
  query.xyz = kf_clouds_.get(k);
  if (cfg_.loop.query_voxel_m > 0) query = odometry3d::voxelDownsample(query, cfg_.loop.query_voxel_m);
  laps.lap(stage.loop_submap);
  const odometry3d::Registration3DResult r = loop_matcher_->align(query, *loop_submap_, guess);
  laps.lap(stage.loop_align);
  LoopRecord rec;
  rec.query = k;
  rec.candidate = j;
  rec.distance_m = (graph_->pose(j).translation() - Tk.translation()).norm();
  rec.fitness_m = r.fitness_m;
  rec.overlap = r.overlap;
  rec.correction_m = (r.T_target_source.translation() - guess.translation()).norm();
  if (!r.converged) rec.reason = "registration: " + r.termination;
  else if (r.fitness_m > cfg_.loop.max_fitness_m) rec.reason = "fitness";
  else if (r.overlap < cfg_.loop.min_overlap) rec.reason = "overlap";
  else if (rec.correction_m > cfg_.loop.max_correction_m) rec.reason = "correction";
  rec.accepted = rec.reason.empty();
  if (rec.accepted) {
    rec.reason = "accepted";
    graph_->addLoop(j, k, r.T_target_source,
                    edgeInformation(r.information, cfg_.loop.information_scale, cfg_.loop.sigma_translation_m,
                                    cfg_.loop.sigma_rotation_rad),
                    backend::makeRobustKernel(cfg_.loop.kernel, cfg_.loop.kernel_width));
    graph_->update();
    ++stats_.loops_accepted;
  } else {
    ++stats_.loops_rejected;
  }
  loop_records_.push_back(rec);
  laps.lap(stage.loop_solve);
}

void Lio3D::finish() {
  drain(true);
  if (graph_->size() == 0) return;
  backend::OptimizerParams p;
  p.max_iterations = 50;
  const backend::OptimizeResult r = graph_->finalSolve(p);
  stats_.final_chi2 = r.final_chi2;
  stats_.final_termination = backend::terminationName(r.termination);
}

std::vector<Lio3D::TrajectoryPose> Lio3D::trajectory() const {
  std::vector<TrajectoryPose> out;
  out.reserve(sweeps_.size());
  for (const auto& s : sweeps_) out.push_back({s.stamp_s, graph_->pose(s.kf) * s.T_kf_base});
  return out;
}

std::vector<Lio3D::TrajectoryPose> Lio3D::keyframePoses() const {
  std::vector<TrajectoryPose> out;
  for (std::size_t k = 0; k < graph_->size(); ++k) out.push_back({graph_->stamp(k), graph_->pose(k)});
  return out;
}

}  // namespace slamnav::slam3d
