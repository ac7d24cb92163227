// Writes an observations-only MRPT rawlog atomically: into a temporary
// sibling, renamed onto the final name by commit(); gzip when the name ends
// in ".gz". Without commit() (error, exception) the temporary is removed.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

namespace mrpt::obs {
class CObservation;
}

namespace slamnav::io {

class RawlogWriter {
 public:
  /// Throws common::Error naming `path` when it cannot be created.
  explicit RawlogWriter(const std::string& path);
  ~RawlogWriter();

  void write(const mrpt::obs::CObservation& obs);
  /// Flush, close and rename onto the final path.
  void commit();
  std::size_t written() const { return written_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t written_ = 0;
};

}  // namespace slamnav::io
