// [live]: how the sensor threads are merged, clocks checked, sensor loss
// detected and the run ended; [device.NAME]: slamnav's own keys of one
// driver section (the driver's keys live in the same section, rawlog-grabber style).
#pragma once

#include <string>

#include "slamnav/config/Field.h"

namespace slamnav::live {

/// [live]
struct LiveParams {
  double duration_s = 0;          ///< 0 = until every device ended or Ctrl-C
  double status_period_s = 1.0;
  bool record = true;
  int read_timeout_ms = 100;
  int merge_wait_ms = 200;
  int queue_capacity = 5000;
  int sensor_timeout_ms = 1000;
  std::string clock_jump_policy = "rebase";
  double clock_backward_tolerance_s = 0.5;
  double clock_forward_tolerance_s = 5.0;
  std::string navigation_config;  ///< INI of the navigator and localizer sections (relative to this INI)
  double goal_tolerance_m = 0.3;
  double goal_yaw_tolerance_deg = 10.0;

  template <class V>
  void visit(V& v) {
    v.field("duration_s", duration_s, "stop after this much wall time (0 = when every device ended, or Ctrl-C)",
            config::nonNegative());
    v.field("status_period_s", status_period_s, "period of the status line on stderr", config::positive());
    v.field("record", record, "write everything received to OUT/recording.rawlog as it arrives (flushed per record)");
    v.field("read_timeout_ms", read_timeout_ms, "the main loop wakes up at least this often without data",
            config::between(1, 10000));
    v.field("merge_wait_ms", merge_wait_ms,
            "a measurement waits at most this long for the other connected devices to pass its stamp "
            "(then it leaves; anything older arriving later is dropped as late by the stream)",
            config::between(0, 60000));
    v.field("queue_capacity", queue_capacity,
            "observations held per device; beyond it the oldest is dropped and counted (replay devices wait instead)",
            config::between(1, 10000000));
    v.field("sensor_timeout_ms", sensor_timeout_ms,
            "a device without data for this long is reported lost (a required one triggers the emergency stop)",
            config::between(1, 600000));
    v.field("clock_jump_policy", clock_jump_policy,
            "a device clock that jumps: rebase (continue from the last stamp + elapsed host time) | keep "
            "(stamps as they are; the stream's stamp checks and late drops apply)",
            config::Choices{{"rebase", "keep"}});
    v.field("clock_backward_tolerance_s", clock_backward_tolerance_s,
            "a device stamp this much older than its previous one is a backward clock jump (smaller steps are "
            "left to the stream's time ordering)",
            config::positive());
    v.field("clock_forward_tolerance_s", clock_forward_tolerance_s,
            "a device stamp step exceeding the elapsed host time by this is a forward clock jump (devices "
            "with a real-time clock only)",
            config::positive());
    v.field("navigation_config", navigation_config,
            "INI with the navigator and [localizer] sections (slamnav navigate's, e.g. navigate.ini; relative to "
            "this file) used with --map / --goal; empty = none");
    v.field("goal_tolerance_m", goal_tolerance_m, "a --goal is reached within this distance", config::positive());
    v.field("goal_yaw_tolerance_deg", goal_yaw_tolerance_deg, "and, when it has a heading, within this angle",
            config::between(0.1, 180));
  }
  void validate() const {}
};

/// slamnav's keys in [device.NAME]; every other key goes to the driver.
struct DeviceParams {
  std::string driver;
  bool required = true;
  double retry_initial_s = 0.5;
  double retry_max_s = 5.0;
  int max_retries = 0;

  template <class V>
  void visit(V& v) {
    v.field("driver", driver,
            "MRPT CGenericSensor class (CRoboPeakLidar, CHokuyoURG, CSickLaserUSB, CVelodyneScanner, "
            "CIMUXSens_MT4, CGPSInterface, ...) or CSlamnavReplaySensor");
    v.field("required", required, "its loss (no data for [live] sensor_timeout_ms) stops the robot base");
    v.field("retry_initial_s", retry_initial_s, "first wait before re-initialising a failed device",
            config::positive());
    v.field("retry_max_s", retry_max_s, "the wait doubles up to this", config::positive());
    v.field("max_retries", max_retries, "consecutive failed re-initialisations before giving up (0 = never)",
            config::between(0, 1000000));
  }
  void validate() const {
    if (driver.empty()) throw config::InvalidParam("driver", "missing: name the MRPT driver class");
    if (retry_max_s < retry_initial_s) throw config::InvalidParam("retry_max_s", "must be >= retry_initial_s");
  }
};

}  // namespace slamnav::live
