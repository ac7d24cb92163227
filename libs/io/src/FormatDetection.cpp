// Which reader a file needs: [input] format, else a look at the first
// decompressed bytes (CARMEN is text, rawlogs are binary), else (empty or
// unreadable file) the extension.
#include <zlib.h>

#include <cctype>

#include "RecordSource.h"

namespace slamnav::io {
namespace {
bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// "carmen" for text, "rawlog" for binary, "" when nothing could be read.
std::string sniff(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return "";
  unsigned char buf[512];
  const int n = gzread(f, buf, sizeof buf);
  gzclose(f);
  if (n <= 0) return "";
  // Control bytes mean binary; bytes >= 0x80 may be UTF-8 text.
  for (int i = 0; i < n; ++i)
    if ((buf[i] < 0x20 && !std::isspace(buf[i])) || buf[i] == 0x7f) return "rawlog";
  return "carmen";
}
}  // namespace

std::string detectFormat(const std::string& path, const std::string& format_param) {
  if (format_param != "auto") return format_param;
  if (const std::string by_content = sniff(path); !by_content.empty()) return by_content;
  std::string p = path;
  for (auto& c : p) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (endsWith(p, ".gz")) p.resize(p.size() - 3);
  if (endsWith(p, ".rawlog")) return "rawlog";
  if (endsWith(p, ".clf") || endsWith(p, ".log") || endsWith(p, ".carmen")) return "carmen";
  return "rawlog";
}

}  // namespace slamnav::io
