#include "slamnav/io/RawlogWriter.h"

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/serialization/CArchive.h>

#include <cstdio>

#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"

namespace slamnav::io {

namespace {
bool endsWithGz(const std::string& p) { return p.size() >= 3 && p.compare(p.size() - 3, 3, ".gz") == 0; }
}  // namespace

struct RawlogWriter::Impl {
  std::string final_path, tmp_path;
  std::unique_ptr<mrpt::io::CStream> stream;
  bool committed = false;
};

RawlogWriter::RawlogWriter(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->final_path = path;
  impl_->tmp_path = common::temporaryPathFor(path);
  bool ok = false;
  if (endsWithGz(path)) {
    auto gz = std::make_unique<mrpt::io::CFileGZOutputStream>();
    ok = gz->open(impl_->tmp_path);
    impl_->stream = std::move(gz);
  } else {
    auto plain = std::make_unique<mrpt::io::CFileOutputStream>();
    ok = plain->open(impl_->tmp_path);
    impl_->stream = std::move(plain);
  }
  if (!ok) throw common::Error(path + ": cannot create output file");
}

RawlogWriter::~RawlogWriter() {
  if (impl_->committed) return;
  impl_->stream.reset();
  std::remove(impl_->tmp_path.c_str());
}

void RawlogWriter::write(const mrpt::obs::CObservation& obs) {
  auto arch = mrpt::serialization::archiveFrom(*impl_->stream);
  arch << obs;
  ++written_;
}

void RawlogWriter::commit() {
  impl_->stream.reset();  // flush and close
  common::commitFile(impl_->tmp_path, impl_->final_path);
  impl_->committed = true;
}

}  // namespace slamnav::io
