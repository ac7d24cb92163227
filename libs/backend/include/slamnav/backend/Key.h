// Variable keys with a robot namespace: the top 8 bits name the robot (a char,
// 0 for single-robot graphs), the low 56 bits the pose index, so several
// robots' graphs can be merged without their ids ever colliding.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace slamnav::backend {

struct Key {
  std::uint64_t value = 0;

  static constexpr int kIndexBits = 56;
  static constexpr std::uint64_t kIndexMask = (std::uint64_t{1} << kIndexBits) - 1;

  constexpr Key() = default;
  constexpr explicit Key(std::uint64_t index, unsigned char robot = 0)
      : value((std::uint64_t{robot} << kIndexBits) | (index & kIndexMask)) {}

  constexpr unsigned char robot() const { return static_cast<unsigned char>(value >> kIndexBits); }
  constexpr std::uint64_t index() const { return value & kIndexMask; }
  /// "17" for robot 0, "b:17" for robot 'b'.
  std::string str() const;

  constexpr bool operator==(const Key& o) const { return value == o.value; }
  constexpr bool operator!=(const Key& o) const { return value != o.value; }
  constexpr bool operator<(const Key& o) const { return value < o.value; }
};

}  // namespace slamnav::backend

template <>
struct std::hash<slamnav::backend::Key> {
  std::size_t operator()(const slamnav::backend::Key& k) const noexcept { return std::hash<std::uint64_t>()(k.value); }
};
