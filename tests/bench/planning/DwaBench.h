// DWA control-cycle timing on a cluttered costmap with a live scan.
#pragma once

#include <string>

#include "slamnav/control/CriticParams.h"
#include "slamnav/control/DwaParams.h"

namespace slamnav::bench {
/// The seed's settings and the shipped ones (ini/navigate.ini) side by side.
std::string runDwaBench(const control::DwaParams& shipped, const control::CriticParams& shipped_critics);
}
