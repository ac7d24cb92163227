// Crash-safe recording: an observations-only MRPT rawlog appended record by
// record, each handed to the kernel with one write() as it arrives (gzip:
// deflated with Z_FULL_FLUSH per record). A process killed at any point
// leaves a file whose every complete record reads back; at most the record
// being written is lost. Not atomic by design: the file grows while recording.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

namespace mrpt::obs {
class CObservation;
}

namespace slamnav::live {

class Recorder {
 public:
  /// Creates (truncates) `path`; ".gz" selects gzip. Throws common::Error naming it.
  explicit Recorder(const std::string& path);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Serialise and write one record; throws common::Error on a write failure.
  void write(const mrpt::obs::CObservation& obs);
  /// Finish the file (gzip trailer); the destructor calls it.
  void close();
  std::size_t records() const { return records_; }
  std::size_t bytes() const { return bytes_; }
  const std::string& path() const { return path_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
  std::size_t records_ = 0, bytes_ = 0;
};

}  // namespace slamnav::live
