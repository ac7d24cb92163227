// Parameters of the scan matchers, INI section [matcher] (the loop-closure
// verifier may load a second copy from its own section).
#pragma once

#include <string>

#include "slamnav/config/Field.h"

namespace slamnav::odometry {

struct MatcherParams {
  /// icp_point_to_point | icp_point_to_line | ndt | hybrid (NDT coarse -> point-to-line fine)
  std::string method = "icp_point_to_line";
  int max_iterations = 30;
  double max_correspondence_m = 1.0;  ///< pairing distance when the caller gives none
  std::string kernel = "geman_mcclure";  ///< none | huber | cauchy | geman_mcclure | tukey
  double kernel_scale_m = 0.0;           ///< 0: a third of the pairing distance (KISS-ICP)
  double convergence_translation_m = 1e-4;
  double convergence_rotation_rad = 1e-5;
  int min_correspondences = 20;
  double min_overlap = 0.3;      ///< gate on the inlier fraction
  double max_fitness_m = 0.15;   ///< gate on the inlier RMS residual
  double inlier_distance_m = 0.3;  ///< distance counted as "overlapping" for overlap/fitness
  double max_correction_m = 2.0;   ///< larger change from the guess = diverged
  double max_correction_deg = 45.0;
  double ndt_cell_m = 1.0;
  double hybrid_rotation_window_deg = 5.0;
  /// 0 disables; eigenvalue / largest of the scaled point-to-line Hessian. Real
  /// ACES/Intel corridors sit at 1e-3..5e-3 and are still better matched than
  /// left to wheel odometry; an open-ended corridor is ~1e-9.
  double degeneracy_eigen_ratio = 1e-3;
  /// Degeneracy by localizability (Localizability2D.h, X-ICP): a translation axis or
  /// the rotation supported by fewer point-to-line pairs than this (normal, or
  /// normalised moment, aligned with it by at least degeneracy_alignment) is
  /// degenerate: the match keeps the guess (the wheel prior) along it. Decided on
  /// the final alignment, in addition to the eigenvalue ratio. 0 = off.
  /// Off by default, measured on the six bench logs ([matcher] only, 2026-12-15):
  /// 10 fixes ACES' central corridor (front end -7.2 % -> -2.3 % of its length,
  /// ATE 0.150 -> 0.120 m) but costs the simulated-odometry CARMEN logs, whose
  /// wheels are worse than a weak match (aces 0.082 -> 0.146, intel 0.076 -> 0.090 m);
  /// 3: ACES 0.129, CARMEN aces 0.089, relations 0.0372 -> 0.0375 m; 5: ACES 0.243
  /// (a loop-closure cascade: ACES responds chaotically to small front-end changes).
  double degeneracy_min_support = 0;
  double degeneracy_alignment = 0.3;
  double min_residual_sigma_m = 0.01;   ///< floor of the residual std used to scale the information
  /// > 0: coarse-to-fine pairing (FineStageMatcher.h): a match that converged with a
  /// larger pairing distance runs again from its result with pairs within this; the
  /// fine result is kept when it passes the gates. 0 = off.
  double fine_correspondence_m = 0;

  template <class V>
  void visit(V& v) {
    v.field("method", method, "icp_point_to_point | icp_point_to_line | ndt | hybrid",
            config::Choices{{"icp_point_to_point", "icp_point_to_line", "ndt", "hybrid"}});
    v.field("max_iterations", max_iterations, "Gauss-Newton iterations", config::between(1, 1000));
    v.field("max_correspondence_m", max_correspondence_m, "pairing distance", config::positive());
    v.field("kernel", kernel, "robust kernel",
            config::Choices{{"none", "huber", "cauchy", "geman_mcclure", "tukey"}});
    v.field("kernel_scale_m", kernel_scale_m, "kernel scale (0 = pairing distance / 3)", config::nonNegative());
    v.field("convergence_translation_m", convergence_translation_m, "stop below this step", config::positive());
    v.field("convergence_rotation_rad", convergence_rotation_rad, "stop below this step", config::positive());
    v.field("min_correspondences", min_correspondences, "fewer pairs = failure", config::atLeast(3));
    v.field("min_overlap", min_overlap, "inlier fraction gate", config::between(0, 1));
    v.field("max_fitness_m", max_fitness_m, "inlier RMS gate", config::positive());
    v.field("inlier_distance_m", inlier_distance_m, "distance of an overlapping point", config::positive());
    v.field("max_correction_m", max_correction_m, "divergence bound on translation", config::positive());
    v.field("max_correction_deg", max_correction_deg, "divergence bound on rotation", config::positive());
    v.field("ndt_cell_m", ndt_cell_m, "NDT cell edge", config::positive());
    v.field("hybrid_rotation_window_deg", hybrid_rotation_window_deg, "fine stage yaw window", config::positive());
    v.field("degeneracy_eigen_ratio", degeneracy_eigen_ratio, "degenerate direction threshold", config::between(0, 1));
    v.field("degeneracy_min_support", degeneracy_min_support,
            "fewer supporting point-to-line pairs along an axis = degenerate (0 = off)", config::nonNegative());
    v.field("degeneracy_alignment", degeneracy_alignment, "|n . axis| (or normalised moment) of a supporting pair",
            config::between(0, 1));
    v.field("min_residual_sigma_m", min_residual_sigma_m, "residual std floor", config::positive());
    v.field("fine_correspondence_m", fine_correspondence_m,
            "> 0: a match converged with a larger pairing distance runs again from its result with pairs within this (0 = off)",
            config::nonNegative());
  }
  void validate() const {}
};

}  // namespace slamnav::odometry
