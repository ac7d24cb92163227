// Beam geometry and sensor mount of a CARMEN laser line, from the line itself
// (ROBOTLASER1), the log's PARAM lines and [carmen] overrides. CARMEN's ray i
// points at start_angle + i * resolution (counter-clockwise); MRPT scans are
// symmetric about their sensor x axis, so the asymmetry goes into the yaw of
// the sensor pose: a 180-beam 1-degree FLASER spans -90..+89 degrees and becomes
// an MRPT scan of aperture 179 degrees on a sensor yawed by -0.5 degrees.
#pragma once

#include <cstddef>
#include <map>
#include <string>

#include "slamnav/common/Pose2.h"
#include "slamnav/io/CarmenParser.h"
#include "slamnav/io/IngestParams.h"

namespace slamnav::io {

struct CarmenScanGeometry {
  double start_angle_rad = 0;  ///< direction of the first ray in the laser frame
  double resolution_rad = 0;   ///< step between rays (counter-clockwise)
  double aperture_rad = 0;     ///< first to last ray: (n - 1) * resolution
  double max_range_m = 80;
  common::Pose2 T_base_laser;  ///< mount on the robot (offsets from PARAM), yaw pi for RLASER
  common::Pose2 T_base_scan;   ///< T_base_laser rotated to the centre of the rays (MRPT sensor pose)
};

/// CARMEN's own guess of the beam spacing from the beam count.
double carmenGuessResolutionRad(std::size_t beams);

CarmenScanGeometry carmenScanGeometry(const CarmenLaser& laser, const CarmenParams& params,
                                      const std::map<std::string, std::string>& log_params);

}  // namespace slamnav::io
