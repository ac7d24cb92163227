// Private helper of the text readers: split a text file into numbered lines of
// numbers, skipping blank lines and '#' comments.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace slamnav::eval::detail {

struct NumericLine {
  std::size_t line = 0;  ///< 1-based line number in the file
  std::vector<double> values;
};

/// Whole contents of `path`; throws common::InputError when it cannot be read.
std::string readWholeFile(const std::string& path);

/// Every data line of `text`. A token that is not a finite number throws
/// common::InputError(name, ..., "line N: ...").
std::vector<NumericLine> numericLines(const std::string& text, const std::string& name);

/// Throws InputError "line N: expected K numbers ..." unless the count matches.
void expectCount(const NumericLine& l, std::size_t count, const std::string& name, const char* format);

}  // namespace slamnav::eval::detail
