// DWA control-cycle timing on a cluttered costmap with a live scan.
#pragma once

#include <string>

namespace slamnav::bench {
std::string runDwaBench();
}
