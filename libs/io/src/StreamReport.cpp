#include "slamnav/io/StreamReport.h"

namespace slamnav::io {

LabelStats* StreamReport::find(const std::string& label) {
  for (auto& l : labels)
    if (l.label == label) return &l;
  return nullptr;
}

const LabelStats* StreamReport::find(const std::string& label) const {
  for (const auto& l : labels)
    if (l.label == label) return &l;
  return nullptr;
}

LabelStats& StreamReport::labelStats(const std::string& label, SensorKind kind) {
  if (auto* l = find(label)) return *l;
  labels.push_back(LabelStats{});
  labels.back().label = label;
  labels.back().kind = kind;
  return labels.back();
}

void StreamReport::addIssue(const StampIssue& issue) {
  ++issue_count;
  if (issues.size() < kMaxListedIssues) issues.push_back(issue);
}

std::size_t StreamReport::delivered() const {
  std::size_t n = 0;
  for (const auto& l : labels) n += l.delivered;
  return n;
}

const char* sensorKindName(SensorKind kind) {
  switch (kind) {
    case SensorKind::Scan2D: return "scan2d";
    case SensorKind::Cloud3D: return "cloud3d";
    case SensorKind::Imu: return "imu";
    case SensorKind::WheelOdometry: return "odometry";
    case SensorKind::Gnss: return "gnss";
    case SensorKind::Other: return "other";
  }
  return "other";
}

}  // namespace slamnav::io
