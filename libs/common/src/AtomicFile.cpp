#include "slamnav/common/AtomicFile.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "slamnav/common/Error.h"

namespace slamnav::common {

std::string temporaryPathFor(const std::string& final_path) {
  return final_path + ".tmp" + std::to_string(::getpid());
}

void commitFile(const std::string& tmp_path, const std::string& final_path) {
  std::error_code ec;
  std::filesystem::rename(tmp_path, final_path, ec);
  if (ec) throw Error(final_path + ": cannot write (rename from temporary failed: " + ec.message() + ")");
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& writer) {
  const std::string tmp = temporaryPathFor(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot open for writing");
    writer(out);
    out.flush();
    if (!out) throw Error(path + ": write failed");
  }
  commitFile(tmp, path);
}

void writeFileAtomically(const std::string& path, const std::string& contents) {
  writeFileAtomically(path, [&](std::ostream& o) { o << contents; });
}

void ensureDirectory(const std::string& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw Error(dir + ": cannot create output directory" + (ec ? " (" + ec.message() + ")" : ""));
}

bool fileExists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

}  // namespace slamnav::common
