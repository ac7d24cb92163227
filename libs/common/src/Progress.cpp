#include "slamnav/common/Progress.h"

#include <cmath>
#include <cstdio>

namespace slamnav::common {

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?:??:??";
  const long s = std::lround(seconds);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

Progress::Progress(std::string what, double total_units, std::string unit, std::ostream* out)
    : what_(std::move(what)),
      unit_(std::move(unit)),
      total_(total_units),
      out_(out),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

Progress::~Progress() { finish(); }

double Progress::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(double done_units, std::uint64_t items) {
  done_ = done_units;
  items_ = items;
  if (!out_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_print_ < std::chrono::milliseconds(250)) return;
  last_print_ = now;
  *out_ << "\r" << line() << std::flush;
}

std::string Progress::line() const {
  const double t = elapsedSeconds();
  const double rate = t > 0 ? static_cast<double>(items_) / t : 0.0;
  char buf[256];
  if (total_ > 0) {
    const double frac = std::min(1.0, done_ / total_);
    const double eta = frac > 0 ? t * (1.0 - frac) / frac : NAN;
    std::snprintf(buf, sizeof buf, "%s: %5.1f %%  %llu %s  %.1f %s/s  ETA %s", what_.c_str(),
                  100.0 * frac, static_cast<unsigned long long>(items_), unit_.c_str(), rate,
                  unit_.c_str(), formatDuration(eta).c_str());
  } else {
    std::snprintf(buf, sizeof buf, "%s: %llu %s  %.1f %s/s", what_.c_str(),
                  static_cast<unsigned long long>(items_), unit_.c_str(), rate, unit_.c_str());
  }
  return buf;
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (!out_) return;
  const double t = elapsedSeconds();
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: done, %llu %s in %.2f s (%.1f %s/s)", what_.c_str(),
                static_cast<unsigned long long>(items_), unit_.c_str(), t,
                t > 0 ? static_cast<double>(items_) / t : 0.0, unit_.c_str());
  *out_ << "\r" << buf << "\x1b[K\n" << std::flush;
}

}  // namespace slamnav::common
