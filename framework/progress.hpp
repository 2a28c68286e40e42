// A progress line for runs longer than a few seconds: silent for short runs, one updating line
// on a terminal, a line every ten seconds in a log file.
#pragma once

#include <chrono>
#include <string>

namespace tidesurf {

class Progress {
 public:
  /// `label` starts each line; `quiet` silences everything (tests, TIDESURF_QUIET=1).
  Progress(std::string label, bool quiet);
  ~Progress();
  /// fraction in [0, 1]; `detail` is what is being done ("t = -1.50 h").
  void update(double fraction, const std::string& detail);
  /// The same with the caller's estimate of the time left (s; NaN: the line's own, from the
  /// fraction's progress), e.g. work units that know a unit's expected length.
  void update(double fraction, const std::string& detail, double left_s);
  /// Ends the line (if one was shown).
  void done();
  double elapsed_s() const;

 private:
  std::string label_;
  bool quiet_;
  bool tty_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
  double moved_from_ = -1;  // first fraction above 0 seen, and when (for the estimate)
  std::chrono::steady_clock::time_point moved_at_;
};

std::string format_duration(double seconds);  ///< "42 s", "3 min 20 s", "1 h 05 min"

}  // namespace tidesurf
