#include "DwaBench.h"
namespace slamnav::bench {
std::string runDwaBench() { return "(DWA bench pending)\n"; }
}
