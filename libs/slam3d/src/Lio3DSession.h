// The 3D lidar-inertial pipeline as a MapSession: picks the sweeps, IMU and
// GNSS of their labels, turns MRPT observations into base-frame values for
// Lio3D (per-point time from the Velodyne packets, or from the azimuth),
// GNSS fixes into local ENU, and writes the outputs.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "slamnav/io/GnssFix.h"
#include "slamnav/io/IngestParams.h"
#include "slamnav/slam/MapSession.h"
#include "slamnav/slam3d/Lio3D.h"

namespace slamnav::slam3d {

class Lio3DSession : public slam::MapSession {
 public:
  Lio3DSession(const Lio3DConfig& cfg, const io::IngestParams& ingest, std::string out_dir);
  void add(const io::Measurement& m) override;
  std::size_t frames() const override { return lio_.stats().sweeps; }
  common::Json finish(const slam::RunInfo& info) override;
  std::string summary() const override;

 private:
  common::Json report(const slam::RunInfo& info) const;
  bool accept(const io::Measurement& m, std::string& label);

  Lio3DConfig cfg_;
  std::string out_dir_;
  Lio3D lio_;
  io::LocalEnuFrame enu_;
  std::string cloud_label_, imu_label_, gnss_label_, wheel_label_;
  std::size_t empty_sweeps_ = 0, imu_without_data_ = 0, gnss_without_fix_ = 0, sweeps_timed_by_azimuth_ = 0;
  std::size_t imu_samples_ = 0;
  double first_imu_s_ = 0, last_imu_s_ = 0, first_sweep_s_ = 0, last_sweep_s_ = 0;
  double seconds_ = 0;
  /// Memory over the run, every kMemorySampleSweeps processed sweeps (and at the end).
  struct MemorySample {
    std::size_t sweep, local_map_points, keyframes;
    double rss_mib, keyframe_cloud_mib_in_memory;
  };
  void sampleMemory();
  std::vector<MemorySample> memory_;
  std::size_t next_memory_sample_ = 50;  // the first sample once the map has started
};

}  // namespace slamnav::slam3d
