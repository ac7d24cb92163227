// Reads whole (possibly gzipped) files through MRPT's CFileGZInputStream.
#include "slamnav/backend/GraphFileIo.h"

#include <mrpt/io/CFileGZInputStream.h>

#include <sstream>

#include "slamnav/common/AtomicFile.h"

namespace slamnav::backend {

GraphFile loadGraphFile(const std::string& path, const GraphReadParams& params) {
  if (!common::fileExists(path)) throw common::InputError(path, common::InputError::kNoRecord, "no such file");
  mrpt::io::CFileGZInputStream in;
  if (!in.open(path)) throw common::InputError(path, common::InputError::kNoRecord, "cannot open");
  std::string text;
  char buf[1 << 16];
  for (std::size_t n; (n = in.Read(buf, sizeof(buf))) > 0;) text.append(buf, n);
  std::istringstream stream(std::move(text));
  return readGraph(stream, path, params);
}

std::size_t saveG2oFile(const std::string& path, const PoseGraph& graph) {
  std::size_t skipped = 0;
  common::writeFileAtomically(path, [&](std::ostream& out) { skipped = writeG2o(out, graph); });
  return skipped;
}

}  // namespace slamnav::backend
