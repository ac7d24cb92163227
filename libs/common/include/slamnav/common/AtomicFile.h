// Output files are written atomically: to a temporary sibling, then renamed,
// so a reader (or a crash) never sees a half-written file under the final name.
#pragma once

#include <fstream>
#include <functional>
#include <string>

namespace slamnav::common {

/// Temporary path used while `final_path` is being written.
std::string temporaryPathFor(const std::string& final_path);

/// Rename `tmp_path` onto `final_path` (atomic on POSIX); throws Error on failure.
void commitFile(const std::string& tmp_path, const std::string& final_path);

/// Write `contents` to `path` atomically.
void writeFileAtomically(const std::string& path, const std::string& contents);

/// Stream `writer` into `path` atomically (text mode ofstream).
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& writer);

/// Create `dir` and its parents if missing; throws Error naming it on failure.
void ensureDirectory(const std::string& dir);

/// True when `path` names an existing regular file.
bool fileExists(const std::string& path);

}  // namespace slamnav::common
