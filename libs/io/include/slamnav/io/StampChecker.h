// Per-sensor time checks (negative, zero, non-increasing stamps, gaps) with a
// policy: drop, keep or repair. Pure: stamps in, verdicts out.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace slamnav::io {

enum class StampPolicy { Drop, Keep, Repair };
/// "drop" | "keep" | "repair"; anything else is a contract violation (config validated it).
StampPolicy parseStampPolicy(const std::string& name);

enum class StampIssueType { Negative, Zero, NonIncreasing, Gap, Late };
const char* stampIssueName(StampIssueType type);

struct StampIssue {
  StampIssueType type = StampIssueType::Gap;
  std::string label;
  std::size_t record = 0;
  double stamp_s = 0;     ///< stamp as read
  double previous_s = 0;  ///< previous accepted stamp of the same sensor (0 if none)
  std::string action;     ///< "dropped" | "kept" | "repaired" | "reported"
};

struct StampVerdict {
  bool keep = true;
  double stamp_s = 0;                 ///< stamp to use (repaired when policy = repair)
  std::optional<StampIssue> problem;  ///< negative / zero / non-increasing
  std::optional<StampIssue> gap;      ///< gap beyond max_gap_s before this stamp
};

/// Two stages, each with the sensor's policy: checkValue() on arrival (negative
/// and zero stamps, independent of order), checkOrder() once time-ordered
/// (non-increasing stamps, i.e. duplicates, and gaps).
class StampChecker {
 public:
  StampChecker(std::string label, StampPolicy policy, double max_gap_s);

  /// Negative or zero stamp (arrival order). Repair: previous good stamp + typical period.
  StampVerdict checkValue(double stamp_s, std::size_t record);
  /// Non-increasing stamp and gap, in delivery (time) order.
  StampVerdict checkOrder(double stamp_s, std::size_t record);

  /// Typical period (running average of accepted steps up to max_gap_s), 0 if unknown.
  double typicalPeriod() const { return period_s_; }

 private:
  StampVerdict apply(StampIssueType type, double stamp_s, std::size_t record, std::optional<double> last) const;
  double repairStep() const;

  std::string label_;
  StampPolicy policy_;
  double max_gap_s_;
  std::optional<double> last_value_s_;  ///< last good stamp on arrival
  std::optional<double> last_order_s_;  ///< last stamp delivered
  double period_s_ = 0;
};

}  // namespace slamnav::io
