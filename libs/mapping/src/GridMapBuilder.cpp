#include "slamnav/mapping/GridMapBuilder.h"

#include <cassert>
#include <cstdio>
#include <limits>
#include <map>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include "MrptConversions.h"
#include "slamnav/common/Error.h"

namespace slamnav::mapping {

using mrpt::maps::COccupancyGridMap2D;

void GridMapParams::validate() const {
  if (!fit_bounds_to_scans && (x_max_m <= x_min_m || y_max_m <= y_min_m))
    throw config::InvalidParam("x_max_m", "bounds are empty (need x_min_m < x_max_m and y_min_m < y_max_m)");
  if (lf_z_hit + lf_z_random > 1.0 + 1e-9)
    throw config::InvalidParam("lf_z_random", "lf_z_hit + lf_z_random must not exceed 1");
}

namespace {
COccupancyGridMap2D::TLikelihoodMethod likelihoodMethod(const std::string& name) {
  static const std::map<std::string, COccupancyGridMap2D::TLikelihoodMethod> kMethods = {
      {"likelihood_field_thrun", COccupancyGridMap2D::lmLikelihoodField_Thrun},
      {"likelihood_field_ii", COccupancyGridMap2D::lmLikelihoodField_II},
      {"ray_tracing", COccupancyGridMap2D::lmRayTracing},
      {"consensus", COccupancyGridMap2D::lmConsensus},
      {"mean_information", COccupancyGridMap2D::lmMeanInformation},
      {"cells_difference", COccupancyGridMap2D::lmCellsDifference}};
  return kMethods.at(name);  // the config Choices guarantee the name
}

void applyOptions(const GridMapParams& p, COccupancyGridMap2D& g) {
  auto& ins = g.insertionOptions;
  ins.maxDistanceInsertion = float(p.max_insertion_range_m);
  ins.maxOccupancyUpdateCertainty = float(p.occupied_update_certainty);
  ins.maxFreenessUpdateCertainty = float(p.free_update_certainty);
  ins.considerInvalidRangesAsFreeSpace = p.invalid_ranges_as_free;
  ins.decimation = uint16_t(p.decimation);
  ins.wideningBeamsWithDistance = p.widen_beams_with_distance;
  auto& lik = g.likelihoodOptions;
  lik.likelihoodMethod = likelihoodMethod(p.likelihood_method);
  lik.LF_stdHit = float(p.lf_sigma_hit_m);
  lik.LF_maxCorrsDistance = float(p.lf_max_correspondence_m);
  lik.LF_zHit = float(p.lf_z_hit);
  lik.LF_zRandom = float(p.lf_z_random);
  lik.LF_maxRange = float(p.lf_max_range_m);
  lik.LF_decimation = uint32_t(p.lf_decimation);
}
}  // namespace

GridMapBuilder::GridMapBuilder(const GridMapParams& params)
    : GridMapBuilder(params, params.x_min_m, params.x_max_m, params.y_min_m, params.y_max_m) {}

GridMapBuilder::GridMapBuilder(const GridMapParams& params, double x_min, double x_max, double y_min, double y_max)
    : grid_(std::make_shared<COccupancyGridMap2D>(float(x_min), float(x_max), float(y_min), float(y_max),
                                                  float(params.resolution_m))) {
  applyOptions(params, *grid_);
}

GridMapBuilder::~GridMapBuilder() = default;

bool GridMapBuilder::insert(const PosedScan& s) {
  assert(s.scan);
  const bool ok = grid_->insertObservation(*s.scan, detail::toMrpt3D(s.T_map_base));
  ++(ok ? inserted_ : rejected_);
  return ok;
}

std::array<double, 4> scanBounds(const std::vector<PosedScan>& scans, double max_range_m, double margin_m) {
  const double inf = std::numeric_limits<double>::infinity();
  std::array<double, 4> b = {inf, -inf, inf, -inf};
  auto grow = [&](double x, double y) {
    b[0] = std::min(b[0], x), b[1] = std::max(b[1], x), b[2] = std::min(b[2], y), b[3] = std::max(b[3], y);
  };
  for (const auto& s : scans) {
    grow(s.T_map_base.x, s.T_map_base.y);
    const common::Pose2 T_map_sensor =
        s.T_map_base * detail::fromMrpt(mrpt::poses::CPose3D(s.scan->sensorPose));
    for (std::size_t i = 0; i < s.scan->getScanSize(); ++i) {
      if (!s.scan->getScanRangeValidity(i)) continue;
      const double r = std::min<double>(s.scan->getScanRange(i), max_range_m);
      const double a = s.scan->getScanAngle(i);
      const Eigen::Vector2d p = T_map_sensor * Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
      grow(p.x(), p.y());
    }
  }
  if (scans.empty()) b = {0, 0, 0, 0};
  return {b[0] - margin_m, b[1] + margin_m, b[2] - margin_m, b[3] + margin_m};
}

std::shared_ptr<COccupancyGridMap2D> buildGridMap(const std::vector<PosedScan>& scans, const GridMapParams& params) {
  const auto b = params.fit_bounds_to_scans
                     ? scanBounds(scans, params.max_insertion_range_m, params.bounds_margin_m)
                     : std::array<double, 4>{params.x_min_m, params.x_max_m, params.y_min_m, params.y_max_m};
  const double cells = (b[1] - b[0]) * (b[3] - b[2]) / (params.resolution_m * params.resolution_m);
  if (cells > params.max_grid_cells) {
    char why[256];
    std::snprintf(why, sizeof why,
                  "grid map of %.0f x %.0f m at %.3f m would have %.3g cells, more than max_grid_cells = %.3g "
                  "(diverged poses?)",
                  b[1] - b[0], b[3] - b[2], params.resolution_m, cells, params.max_grid_cells);
    throw common::Error(why);
  }
  GridMapBuilder builder(params, b[0], b[1], b[2], b[3]);
  for (const auto& s : scans) builder.insert(s);
  return builder.grid();
}

}  // namespace slamnav::mapping
