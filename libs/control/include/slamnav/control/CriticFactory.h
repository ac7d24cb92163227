// The one place critic names become objects.
#pragma once

#include <string>
#include <vector>

#include "slamnav/control/Critic.h"
#include "slamnav/control/CriticParams.h"

namespace slamnav::control {

std::vector<std::string> knownCriticNames();
/// Throws std::invalid_argument for an unknown name (CriticParams::validate reports it first).
CriticList makeCritics(const CriticParams& p);

}  // namespace slamnav::control
