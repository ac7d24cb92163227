// Summary statistics of a set of non-negative errors.
#pragma once

#include <cstddef>
#include <vector>

namespace slamnav::eval {

struct ErrorStats {
  std::size_t count = 0;
  double rmse = 0, mean = 0, median = 0, std = 0, min = 0, max = 0;  ///< std: population
};

ErrorStats errorStats(std::vector<double> errors);

}  // namespace slamnav::eval
