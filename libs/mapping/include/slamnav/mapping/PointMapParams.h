// Point-cloud map parameters, INI section [point_map].
#pragma once

#include "slamnav/config/Field.h"

namespace slamnav::mapping {

struct PointMapParams {
  double min_point_spacing_m = 0.05;  ///< consecutive points of a scan closer than this are merged
  bool interpolate_gaps = false;
  double max_interpolation_gap_m = 0.5;

  template <class V>
  void visit(V& v) {
    v.field("min_point_spacing_m", min_point_spacing_m, "thinning of consecutive scan points", config::nonNegative());
    v.field("interpolate_gaps", interpolate_gaps, "fill gaps between consecutive points");
    v.field("max_interpolation_gap_m", max_interpolation_gap_m, "largest gap that is filled", config::positive());
  }
  void validate() const {}
};

}  // namespace slamnav::mapping
