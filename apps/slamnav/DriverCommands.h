// The commands built into bin/slamnav-hw, the executable that links MRPT's
// hardware-driver library (mrpt-hwdrivers and its ~330 shared libraries:
// cameras, lidars, GNSS, joysticks...). `slamnav` registers the same names as
// forwarders, so every other command starts without loading those libraries.
#pragma once

namespace slamnav::app {

/// The executable beside bin/slamnav that runs the commands below.
inline constexpr const char* kDriverExecutable = "slamnav-hw";

inline constexpr const char* kLiveSummary =
    "SLAM live from MRPT sensor drivers (or a log through the replay sensor), recording as it goes; "
    "or localization and navigation on a prior map";
inline constexpr const char* kLiveUsage =
    "live --config ini/live-X.ini --out DIR [--duration-s S] [--map MAP [--initial-pose x,y,yaw_deg] "
    "[--goal x,y[,yaw_deg]]... [--goals FILE]] | --config ini/live-X.ini --dry-run [--out DIR]";

inline constexpr const char* kSimulateSummary =
    "simulate a 3D scenario into a rawlog (VLP-16, IMU, GPS, odometry) with ground truth";
inline constexpr const char* kSimulateUsage =
    "simulate --scenario scenarios/3d-*.ini --out FILE.rawlog[.gz] [--gt FILE.tum]";

}  // namespace slamnav::app
