#include "slamnav/io/StampChecker.h"

#include <cassert>

namespace slamnav::io {

namespace {
constexpr double kUnknownPeriodS = 1e-3;  // repair step before any period was seen
constexpr double kPeriodSmoothing = 0.05;
}  // namespace

StampPolicy parseStampPolicy(const std::string& name) {
  if (name == "keep") return StampPolicy::Keep;
  if (name == "repair") return StampPolicy::Repair;
  assert(name == "drop");
  return StampPolicy::Drop;
}

const char* stampIssueName(StampIssueType type) {
  switch (type) {
    case StampIssueType::Negative: return "negative";
    case StampIssueType::Zero: return "zero";
    case StampIssueType::NonIncreasing: return "non-increasing";
    case StampIssueType::Gap: return "gap";
    case StampIssueType::Late: return "late";
  }
  return "?";
}

StampChecker::StampChecker(std::string label, StampPolicy policy, double max_gap_s)
    : label_(std::move(label)), policy_(policy), max_gap_s_(max_gap_s) {}

double StampChecker::repairStep() const { return period_s_ > 0 ? period_s_ : kUnknownPeriodS; }

StampVerdict StampChecker::apply(StampIssueType type, double stamp_s, std::size_t record,
                                 std::optional<double> last) const {
  StampVerdict v;
  v.stamp_s = stamp_s;
  StampIssue issue{type, label_, record, stamp_s, last.value_or(0.0), "kept"};
  if (policy_ == StampPolicy::Repair && last) {
    issue.action = "repaired";
    v.stamp_s = *last + repairStep();
  } else if (policy_ != StampPolicy::Keep) {
    issue.action = "dropped";  // repair without a previous stamp drops too
    v.keep = false;
  }
  v.problem = issue;
  return v;
}

StampVerdict StampChecker::checkValue(double stamp_s, std::size_t record) {
  if (stamp_s < 0 || stamp_s == 0) {
    const auto type = stamp_s < 0 ? StampIssueType::Negative : StampIssueType::Zero;
    const StampVerdict v = apply(type, stamp_s, record, last_value_s_);
    if (v.keep && v.stamp_s > 0) last_value_s_ = v.stamp_s;
    return v;
  }
  last_value_s_ = stamp_s;
  return StampVerdict{true, stamp_s, std::nullopt, std::nullopt};
}

StampVerdict StampChecker::checkOrder(double stamp_s, std::size_t record) {
  StampVerdict v{true, stamp_s, std::nullopt, std::nullopt};
  if (last_order_s_ && stamp_s <= *last_order_s_) {
    v = apply(StampIssueType::NonIncreasing, stamp_s, record, last_order_s_);
    if (!v.keep || v.problem->action == "kept") return v;  // a kept stamp does not move the reference
  }
  if (last_order_s_) {
    const double dt = v.stamp_s - *last_order_s_;
    if (dt > max_gap_s_)
      v.gap = StampIssue{StampIssueType::Gap, label_, record, v.stamp_s, *last_order_s_, "reported"};
    else if (!v.problem)
      period_s_ = period_s_ > 0 ? (1 - kPeriodSmoothing) * period_s_ + kPeriodSmoothing * dt : dt;
  }
  last_order_s_ = v.stamp_s;
  return v;
}

}  // namespace slamnav::io
