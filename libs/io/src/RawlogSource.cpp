// MRPT rawlogs, plain or gzip, both formats (action/sensory-frame pairs and
// observations only), one serialized object per read. We read objects
// ourselves (rather than CRawlog::getActionObservationPairOrObservation, which
// prints and returns false on any error) so that a clean end of file can be
// told from a record cut in the middle: bytes consumed since the last
// complete object decide.
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <sys/stat.h>

#include "ObservationAdapter.h"
#include "RecordSource.h"
#include "slamnav/common/Error.h"

namespace slamnav::io {
namespace {

using namespace mrpt::obs;

/// Forwards reads and counts the (uncompressed) bytes consumed.
class CountingStream : public mrpt::io::CStream {
 public:
  explicit CountingStream(mrpt::io::CFileGZInputStream& in) : in_(in) {}
  size_t Read(void* buf, size_t n) override {
    const size_t got = in_.Read(buf, n);
    consumed_ += got;
    return got;
  }
  size_t Write(const void*, size_t) override { return 0; }
  uint64_t Seek(int64_t, mrpt::io::CStream::TSeekOrigin) override { return consumed_; }
  uint64_t getTotalBytesCount() const override { return in_.getTotalBytesCount(); }
  uint64_t getPosition() const override { return consumed_; }
  uint64_t consumed() const { return consumed_; }

 private:
  mrpt::io::CFileGZInputStream& in_;
  uint64_t consumed_ = 0;
};

class RawlogSource : public RecordSource {
 public:
  explicit RawlogSource(const std::string& path) : path_(path), counting_(file_), archive_(counting_) {
    using common::InputError;
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) throw InputError(path, InputError::kNoRecord, "no such file");
    if (S_ISDIR(st.st_mode)) throw InputError(path, InputError::kNoRecord, "is a directory, not a file");
    bool opened = false;
    try {
      opened = file_.open(path);
    } catch (const std::exception&) {
    }
    if (!opened) throw InputError(path, InputError::kNoRecord, "cannot open for reading");
    total_ = file_.getTotalBytesCount();
  }

  std::optional<std::vector<SourceMeasurement>> read(StreamReport& report) override {
    const auto obj = readObject();
    if (!obj) return std::nullopt;
    const std::size_t record = record_++;
    report.records = record_;
    std::vector<SourceMeasurement> out;
    if (auto o = std::dynamic_pointer_cast<CObservation>(obj)) {
      sawObservations_ = true;
      out.push_back(adaptObservation(o, record));
    } else if (auto sf = std::dynamic_pointer_cast<CSensoryFrame>(obj)) {
      sawFrames_ = true;
      for (const auto& o : *sf) out.push_back(adaptObservation(o, record));
      // The odometry up to this frame goes first: with equal stamps it is delivered before the scans.
      if (pending_action_) out.insert(out.begin(), actionOdometry(out, report));
    } else if (auto acts = std::dynamic_pointer_cast<CActionCollection>(obj)) {
      sawFrames_ = true;
      takeActions(*acts, record, report);
    } else {
      report.other_classes[obj->GetRuntimeClass()->className]++;
    }
    return out;
  }

  double fractionRead() const override {
    if (total_ == 0) return 0.0;
    return std::min(1.0, static_cast<double>(file_.getPosition()) / static_cast<double>(total_));
  }

  std::string formatName() const override {
    if (sawFrames_ && sawObservations_) return "rawlog (mixed)";
    return sawFrames_ ? "rawlog (actions/sensory frames)" : "rawlog (observations)";
  }

 private:
  mrpt::serialization::CSerializable::Ptr readObject() {
    const uint64_t before = counting_.consumed();
    try {
      return archive_.ReadObject();
    } catch (const mrpt::serialization::CExceptionEOF&) {
      if (counting_.consumed() == before) return nullptr;  // clean end between records
      throw common::TruncatedInputError(path_, record_, "file ends in the middle of this record");
    } catch (const std::exception& e) {
      if (file_.checkEOF())
        throw common::TruncatedInputError(path_, record_, "file ends in the middle of this record (truncated?)");
      throw common::TruncatedInputError(path_, record_, std::string("corrupt record: ") + firstLine(e.what()));
    }
  }

  /// The useful line of an MRPT exception text ("==== MRPT exception ====\nMessage: ...").
  static std::string firstLine(const std::string& s) {
    std::string t = s;
    if (const auto m = t.find("Message:"); m != std::string::npos) t = t.substr(m + 8);
    t.erase(0, t.find_first_not_of(" \t\n"));
    const auto nl = t.find('\n');
    t = nl == std::string::npos ? t : t.substr(0, nl);
    return t.empty() ? "unreadable serialized object" : t;
  }

  /// Keep the 2D odometry increment; it is delivered with the next sensory frame.
  void takeActions(const CActionCollection& acts, std::size_t record, StreamReport& report) {
    for (const auto& a : acts) {
      auto mov = std::dynamic_pointer_cast<CActionRobotMovement2D>(a.get_ptr());
      if (!mov) {
        report.other_classes[a->GetRuntimeClass()->className]++;
        continue;
      }
      pending_action_ = mov;
      action_record_ = record;
    }
  }

  /// The accumulated odometry as a CObservationOdometry stamped like the action
  /// (or, without stamp, like the frame it precedes).
  SourceMeasurement actionOdometry(const std::vector<SourceMeasurement>& frame, StreamReport& report) {
    const auto& mov = *pending_action_;
    mrpt::poses::CPose2D inc;
    mov.poseChange->getMean(inc);
    odom_ = odom_ + inc;
    auto o = std::make_shared<CObservationOdometry>();
    o->sensorLabel = "ODOM";
    o->odometry = odom_;
    o->hasEncodersInfo = mov.hasEncodersInfo;
    o->encoderLeftTicks = mov.encoderLeftTicks;
    o->encoderRightTicks = mov.encoderRightTicks;
    o->velocityLocal = mov.velocityLocal;
    o->hasVelocities = mov.velocityLocal.vx != 0 || mov.velocityLocal.vy != 0 || mov.velocityLocal.omega != 0;
    o->timestamp = mov.timestamp;
    if (o->timestamp == INVALID_TIMESTAMP && !frame.empty()) {
      o->timestamp = frame.front().m.obs->timestamp;
      for (const auto& s : frame) o->timestamp = std::min(o->timestamp, s.m.obs->timestamp);
      report.inferred_action_stamps++;
    }
    pending_action_.reset();
    return adaptObservation(o, action_record_);
  }

  std::string path_;
  mrpt::io::CFileGZInputStream file_;
  CountingStream counting_;
  mrpt::serialization::CArchiveStreamBase<CountingStream> archive_;
  uint64_t total_ = 0;
  std::size_t record_ = 0;
  bool sawFrames_ = false, sawObservations_ = false;
  std::shared_ptr<CActionRobotMovement2D> pending_action_;
  std::size_t action_record_ = 0;
  mrpt::poses::CPose2D odom_;
};

}  // namespace

std::unique_ptr<RecordSource> openRawlogSource(const std::string& path) {
  return std::make_unique<RawlogSource>(path);
}

}  // namespace slamnav::io
