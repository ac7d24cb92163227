#include "RunRecorder.h"

#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/serialization/CArchive.h>

#include <cstdio>

#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"

namespace slamnav::sim {

RunRecorder::RunRecorder(std::string path) : path_(std::move(path)), tmp_(common::temporaryPathFor(path_)) {
  out_ = std::make_unique<mrpt::io::CFileGZOutputStream>();
  if (!out_->open(tmp_, 1)) throw common::Error(path_ + ": cannot open for writing");
}

RunRecorder::~RunRecorder() {
  if (out_) {
    out_->close();
    std::remove(tmp_.c_str());
  }
}

void RunRecorder::record(Simulator& sim) {
  const auto stamp = mrpt::Clock::fromDouble(sim.stamp());
  auto odo = std::make_shared<mrpt::obs::CObservationOdometry>();
  odo->sensorLabel = "ODOMETRY";
  odo->timestamp = stamp;
  const auto& T_odom = sim.robot().T_odom_base();
  odo->odometry = mrpt::poses::CPose2D(T_odom.x, T_odom.y, T_odom.yaw);
  odo->hasVelocities = true;
  odo->velocityLocal = {sim.robot().v(), 0, sim.robot().w()};
  auto gt = std::make_shared<mrpt::obs::CObservationRobotPose>();
  gt->sensorLabel = "GROUND_TRUTH";
  gt->timestamp = stamp;
  const auto& T = sim.robot().T_world_base();
  gt->pose.mean = mrpt::poses::CPose3D(T.x, T.y, 0, T.yaw, 0, 0);
  auto arch = mrpt::serialization::archiveFrom(*out_);
  arch << *sim.scan() << *odo << *gt;
}

void RunRecorder::commit() {
  out_->close();
  out_.reset();
  common::commitFile(tmp_, path_);
}

}  // namespace slamnav::sim
