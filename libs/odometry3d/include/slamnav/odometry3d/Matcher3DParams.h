// Parameters of the 3D registration strategies, INI section [matcher3d].
#pragma once

#include <string>

#include "slamnav/config/Field.h"

namespace slamnav::odometry3d {

struct Matcher3DParams {
  std::string method = "icp";  ///< ndt | icp (point-to-plane) | hybrid (NDT coarse -> ICP fine)
  int max_iterations = 30;
  double max_correspondence_m = 1.0;     ///< ICP pairing distance when the caller gives none
  std::string kernel = "geman_mcclure";  ///< none | huber | cauchy | geman_mcclure | tukey
  double kernel_scale_m = 0.0;           ///< 0: a third of the pairing distance (KISS-ICP)
  double convergence_translation_m = 1e-4;
  double convergence_rotation_rad = 1e-5;
  int min_correspondences = 50;
  double min_overlap = 0.5;        ///< gate on the inlier fraction (right: > 0.9, a wrong basin: ~0.4)
  double max_fitness_m = 0.3;      ///< gate on the inlier RMS distance
  double inlier_distance_m = 0.5;  ///< distance counted as "overlapping"
  double max_correction_m = 3.0;   ///< larger change from the guess = diverged
  double max_correction_deg = 30.0;
  double point_to_point_weight = 0.1;  ///< weight of pairs whose target point has no normal
  double ndt_outlier_ratio = 0.55;  ///< Magnusson's p_outlier (PCL's default)
  int ndt_max_iterations = 15;      ///< NDT alone, or the coarse stage of hybrid
  double hybrid_rotation_window_deg = 5.0;  ///< the fine stage may turn this far from the coarse result
  /// Degeneracy by localizability (X-ICP, Tuna et al., T-RO 2024): per principal direction of the
  /// translation and of the rotation part of the point-to-plane Hessian, the number of pairs whose
  /// normal (translation) or normalised moment |p x n| / |p| (rotation) is aligned with it by at
  /// least degeneracy_alignment; fewer than degeneracy_min_support pairs = degenerate. Noise-tilted
  /// normals on corridor walls never count, a few oblique walls do. 0 = the eigenvalue ratio below.
  double degeneracy_min_support = 10;
  double degeneracy_alignment = 0.3;
  /// Only with degeneracy_min_support = 0 (0 disables): eigenvalue / largest of the scaled 6x6
  /// Hessian below = degenerate direction (Zhang et al.; flags yaw in open scenes, see README).
  double degeneracy_eigen_ratio = 1e-3;
  double min_residual_sigma_m = 0.01;  ///< floor of the residual std that scales the information

  template <class V>
  void visit(V& v) {
    v.field("method", method, "ndt | icp | hybrid", config::Choices{{"ndt", "icp", "hybrid"}});
    v.field("max_iterations", max_iterations, "ICP Gauss-Newton iterations", config::between(1, 1000));
    v.field("max_correspondence_m", max_correspondence_m, "ICP pairing distance", config::positive());
    v.field("kernel", kernel, "robust kernel", config::Choices{{"none", "huber", "cauchy", "geman_mcclure", "tukey"}});
    v.field("kernel_scale_m", kernel_scale_m, "kernel scale (0 = pairing distance / 3)", config::nonNegative());
    v.field("convergence_translation_m", convergence_translation_m, "stop below this step", config::positive());
    v.field("convergence_rotation_rad", convergence_rotation_rad, "stop below this step", config::positive());
    v.field("min_correspondences", min_correspondences, "fewer pairs = failure", config::atLeast(6));
    v.field("min_overlap", min_overlap, "inlier fraction gate", config::between(0, 1));
    v.field("max_fitness_m", max_fitness_m, "inlier RMS gate", config::positive());
    v.field("inlier_distance_m", inlier_distance_m, "distance of an overlapping point", config::positive());
    v.field("max_correction_m", max_correction_m, "divergence bound on translation", config::positive());
    v.field("max_correction_deg", max_correction_deg, "divergence bound on rotation", config::positive());
    v.field("point_to_point_weight", point_to_point_weight, "weight of pairs without a target normal",
            config::between(0, 1));
    v.field("ndt_outlier_ratio", ndt_outlier_ratio, "NDT outlier ratio", config::between(0, 0.99));
    v.field("ndt_max_iterations", ndt_max_iterations, "NDT iterations", config::between(1, 1000));
    v.field("hybrid_rotation_window_deg", hybrid_rotation_window_deg, "fine stage rotation window", config::positive());
    v.field("degeneracy_min_support", degeneracy_min_support,
            "pairs aligned with a direction needed to observe it (0 = eigenvalue ratio)", config::nonNegative());
    v.field("degeneracy_alignment", degeneracy_alignment, "|n . v| (or normalised moment) of a supporting pair",
            config::between(0, 1));
    v.field("degeneracy_eigen_ratio", degeneracy_eigen_ratio,
            "degenerate direction threshold when degeneracy_min_support = 0", config::between(0, 1));
    v.field("min_residual_sigma_m", min_residual_sigma_m, "residual std floor", config::positive());
  }
  void validate() const {}
};

}  // namespace slamnav::odometry3d
