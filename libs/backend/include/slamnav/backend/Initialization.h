// Initial guesses for graphs whose values are bad or missing.
//  - spanningTreeInit: compose relative-pose measurements along a breadth-first
//    spanning tree from the anchors (odometry chaining for edge-only files).
//  - chordalInit: rotation first, by chordal relaxation (Martinec & Pajdla 2007;
//    Carlone et al., ICRA 2015 "Initialization techniques for 3D SLAM", §III-B):
//    a linear least-squares problem in the rotation matrices, each projected
//    back onto SO(d), then translations by linear least squares with the
//    rotations fixed. It escapes the local minima LM falls into from a poor guess.
#pragma once

#include <optional>
#include <vector>

#include "slamnav/backend/PoseGraph.h"

namespace slamnav::backend {

/// `trusted[v]` (optional) marks variables whose values are kept and serve as
/// roots; by default the gauge anchors are the roots. Variables unreachable
/// through relative-pose factors keep their values.
std::vector<Variable> spanningTreeInit(const PoseGraph& graph, const std::vector<bool>& trusted = {});

/// Chordal rotation + linear translation initialisation over the relative-pose
/// factors. Anchors keep their values. Needs every relative factor on Se2 or Se3.
std::vector<Variable> chordalInit(const PoseGraph& graph);

/// The value of `unknown` that satisfies the relative-pose factor `f` exactly,
/// given `known` (`known_is_a`: it is the factor's first key); nullopt for
/// factors that are not relative poses.
std::optional<Variable> predictAcross(const Factor& f, const Variable& known, bool known_is_a,
                                      const Variable& unknown);

}  // namespace slamnav::backend
