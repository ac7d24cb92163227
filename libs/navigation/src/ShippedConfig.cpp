#include "slamnav/navigation/ShippedConfig.h"

namespace slamnav::navigation {

const std::string& shippedNavigateIni() {
  static const std::string text =
#include "ShippedNavigateIni.inc"
      ;
  return text;
}

}  // namespace slamnav::navigation
