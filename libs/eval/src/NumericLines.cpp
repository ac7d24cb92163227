#include "NumericLines.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <zlib.h>

#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"

namespace slamnav::eval::detail {

using common::InputError;

std::string readWholeFile(const std::string& path) {
  // zlib reads plain and gzipped files alike.
  gzFile f = common::fileExists(path) ? gzopen(path.c_str(), "rb") : nullptr;
  if (!f) throw InputError(path, InputError::kNoRecord, "cannot open for reading");
  std::string out;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof buf)) > 0) out.append(buf, std::size_t(n));
  int err = Z_OK;
  const char* msg = gzerror(f, &err);  // Z_BUF_ERROR: the gzip stream was cut
  const std::string why = msg ? msg : "";
  gzclose(f);
  if (n < 0 || err == Z_BUF_ERROR)
    throw common::TruncatedInputError(path, InputError::kNoRecord, "read failed (" + why + ")");
  return out;
}

std::vector<NumericLine> numericLines(const std::string& text, const std::string& name) {
  std::vector<NumericLine> out;
  std::istringstream in(text);
  std::string raw;
  for (std::size_t line = 1; std::getline(in, raw); ++line) {
    const auto hash = raw.find('#');
    if (hash != std::string::npos) raw.resize(hash);
    std::istringstream tokens(raw);
    NumericLine l{line, {}};
    for (std::string tok; tokens >> tok;) {
      char* end = nullptr;
      const double v = std::strtod(tok.c_str(), &end);
      if (end != tok.c_str() + tok.size() || !std::isfinite(v))
        throw InputError(name, InputError::kNoRecord,
                         "line " + std::to_string(line) + ": '" + tok + "' is not a finite number");
      l.values.push_back(v);
    }
    if (!l.values.empty()) out.push_back(std::move(l));
  }
  return out;
}

void expectCount(const NumericLine& l, std::size_t count, const std::string& name, const char* format) {
  if (l.values.size() == count) return;
  throw InputError(name, InputError::kNoRecord,
                   "line " + std::to_string(l.line) + ": expected " + std::to_string(count) + " numbers (" +
                       format + "), got " + std::to_string(l.values.size()));
}

}  // namespace slamnav::eval::detail
