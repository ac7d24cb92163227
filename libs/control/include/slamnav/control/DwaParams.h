// Dynamic-window parameters: limits, window, sampling and rollout (seed 001 §4.2 defaults).
#pragma once

#include "slamnav/config/Field.h"

namespace slamnav::control {

struct DwaParams {
  double min_v_mps = 0.0;
  double max_v_mps = 0.5;
  double max_w_radps = 1.0;
  double acc_v_mps2 = 0.8;
  double acc_w_radps2 = 2.0;
  double control_period_s = 0.1;  ///< the window spans what the limits allow in one period
  double sim_time_s = 3.0;
  double sim_dt_s = 0.1;
  int v_samples = 11;
  int w_samples = 21;
  double scan_margin_m = 0.05;  ///< raw scan points closer than footprint + this are contact
  /// No rollout legal (the robot has drifted into the planner's inflation margin,
  /// e.g. in a doorway with a late pose): score again with the exact footprint
  /// against lethal cells and this scan margin, so it can drive out instead of
  /// braking into recoveries. Negative = no such second pass.
  double escape_scan_margin_m = -1.0;  ///< off by default (the seed's DWA); ini/navigate.ini: 0.02

  template <class V>
  void visit(V& v) {
    v.field("min_v_mps", min_v_mps, "lowest forward speed (negative allows reversing)");
    v.field("max_v_mps", max_v_mps, "highest forward speed", config::positive());
    v.field("max_w_radps", max_w_radps, "highest yaw rate magnitude", config::positive());
    v.field("acc_v_mps2", acc_v_mps2, "linear acceleration limit", config::positive());
    v.field("acc_w_radps2", acc_w_radps2, "angular acceleration limit", config::positive());
    v.field("control_period_s", control_period_s, "controller cycle, sets the window width", config::positive());
    v.field("sim_time_s", sim_time_s, "rollout horizon", config::positive());
    v.field("sim_dt_s", sim_dt_s, "rollout step", config::positive());
    v.field("v_samples", v_samples, "linear velocity samples in the window", config::between(1, 1000));
    v.field("w_samples", w_samples, "angular velocity samples in the window", config::between(1, 1000));
    v.field("scan_margin_m", scan_margin_m, "safety margin around the footprint for raw scan points",
            config::nonNegative());
    v.field("escape_scan_margin_m", escape_scan_margin_m,
            "scan margin of the exact-footprint pass when no rollout is legal, negative = no such pass");
  }
  void validate() const {
    if (min_v_mps >= max_v_mps) throw config::InvalidParam("min_v_mps", "must be below max_v_mps");
    if (sim_dt_s > sim_time_s) throw config::InvalidParam("sim_dt_s", "must not exceed sim_time_s");
  }
};

}  // namespace slamnav::control
