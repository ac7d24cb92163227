#include "slamnav/backend/Key.h"

namespace slamnav::backend {

std::string Key::str() const {
  if (robot() == 0) return std::to_string(index());
  return std::string(1, static_cast<char>(robot())) + ":" + std::to_string(index());
}

}  // namespace slamnav::backend
