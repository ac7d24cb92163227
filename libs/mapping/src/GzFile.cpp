#include "GzFile.h"

#include <zlib.h>

#include <algorithm>
#include <cstdio>

#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"

namespace slamnav::mapping::detail {

void writeGzFile(const std::string& path, const void* bytes, std::size_t size) {
  const std::string tmp = common::temporaryPathFor(path);
  gzFile f = gzopen(tmp.c_str(), "wb1R");  // level 1, Z_RLE
  if (!f) throw common::Error(path + ": cannot open for writing");
  const char* p = static_cast<const char*>(bytes);
  bool ok = true;
  while (ok && size > 0) {
    const unsigned chunk = static_cast<unsigned>(std::min<std::size_t>(size, 1u << 30));
    ok = gzwrite(f, p, chunk) == int(chunk);
    p += chunk, size -= chunk;
  }
  ok = gzclose(f) == Z_OK && ok;
  if (!ok) {
    std::remove(tmp.c_str());
    throw common::Error(path + ": cannot write (disk full?)");
  }
  common::commitFile(tmp, path);
}

}  // namespace slamnav::mapping::detail
