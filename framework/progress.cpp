#include "framework/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace tidesurf {

namespace {
constexpr double kShowAfter = 2.0;     // s: shorter runs print nothing
constexpr double kTtyInterval = 0.25;  // s between redraws on a terminal
constexpr double kLogInterval = 10.0;  // s between lines in a log
}  // namespace

std::string format_duration(double s) {
  char buf[64];
  if (!std::isfinite(s)) return "?";
  if (s < 60) std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%d h %02d min", static_cast<int>(s / 3600), (static_cast<int>(s) / 60) % 60);
  return buf;
}

Progress::Progress(std::string label, bool quiet)
    : label_(std::move(label)),
      quiet_(quiet || std::getenv("TIDESURF_QUIET") != nullptr),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() { done(); }

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(double fraction, const std::string& detail) { update(fraction, detail, NAN); }

void Progress::update(double fraction, const std::string& detail, double left_s) {
  if (quiet_) return;
  auto now = std::chrono::steady_clock::now();
  double elapsed = std::chrono::duration<double>(now - start_).count();
  double since = std::chrono::duration<double>(now - last_).count();
  // The estimate comes from the progress since the fraction first moved, not since start:
  // a run that resumed at 60 % or spent half an hour building a bed at 0 % would otherwise
  // be promised far too long (or too short) a remainder.
  if (moved_from_ < 0 && fraction > 0) {
    moved_from_ = fraction;
    moved_at_ = now;
  }
  if (elapsed < kShowAfter) return;
  if (shown_ && since < (tty_ ? kTtyInterval : kLogInterval)) return;
  last_ = now;
  const double moving = std::chrono::duration<double>(now - moved_at_).count();
  double left = std::isfinite(left_s)                           ? left_s
                : (moved_from_ >= 0 && fraction > moved_from_ + 1e-9) ? moving * (1.0 - fraction) / (fraction - moved_from_)
                                                                      : NAN;
  std::fprintf(stderr, "%s[%s] %5.1f%%  %s  elapsed %s, ~%s left%s", tty_ ? "\r" : "", label_.c_str(),
               100.0 * fraction, detail.c_str(), format_duration(elapsed).c_str(), format_duration(left).c_str(),
               tty_ ? "   " : "\n");
  std::fflush(stderr);
  shown_ = true;
}

void Progress::done() {
  if (shown_ && tty_) std::fprintf(stderr, "\n");
  shown_ = false;
}

}  // namespace tidesurf
