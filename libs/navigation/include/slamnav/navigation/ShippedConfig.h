// The text of ini/navigate.ini as shipped, compiled in: `slamnav navigate`
// without --config loads exactly these values (not the component defaults, which
// keep the seed's numbers), so a run without a file cannot silently diverge
// from the documented configuration.
#pragma once

#include <string>

namespace slamnav::navigation {

/// ini/navigate.ini at build time (CMake re-reads it when it changes).
const std::string& shippedNavigateIni();

/// The name errors and logs give the built-in text.
inline const char* kShippedNavigateIniName = "ini/navigate.ini (built in)";

}  // namespace slamnav::navigation
