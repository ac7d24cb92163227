// slamnav live / slamnav simulate run in bin/slamnav-hw, the executable that
// links MRPT's hardware drivers (DriverCommands.h); here they only forward.
#include "Command.h"
#include "DriverCommands.h"

namespace slamnav::app {

SLAMNAV_FORWARDED_COMMAND(live, "live", kLiveSummary, kLiveUsage, kDriverExecutable);
SLAMNAV_FORWARDED_COMMAND(simulate, "simulate", kSimulateSummary, kSimulateUsage, kDriverExecutable);

}  // namespace slamnav::app
