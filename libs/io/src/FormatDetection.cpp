// Which reader a file needs: [input] format, else the extension, else a look
// at the first decompressed bytes (CARMEN is text, rawlogs are binary).
#include <zlib.h>

#include <cctype>

#include "RecordSource.h"

namespace slamnav::io {
namespace {
bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool looksLikeText(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return false;
  unsigned char buf[512];
  const int n = gzread(f, buf, sizeof buf);
  gzclose(f);
  if (n <= 0) return false;
  for (int i = 0; i < n; ++i)
    if (!std::isprint(buf[i]) && !std::isspace(buf[i])) return false;
  return true;
}
}  // namespace

std::string detectFormat(const std::string& path, const std::string& format_param) {
  if (format_param != "auto") return format_param;
  std::string p = path;
  for (auto& c : p) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (endsWith(p, ".gz")) p.resize(p.size() - 3);
  if (endsWith(p, ".rawlog")) return "rawlog";
  if (endsWith(p, ".clf") || endsWith(p, ".log") || endsWith(p, ".carmen")) return "carmen";
  return looksLikeText(path) ? "carmen" : "rawlog";
}

}  // namespace slamnav::io
