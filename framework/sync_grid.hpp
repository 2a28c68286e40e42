// The sync-time grid, defined once: t_k = start + k sync for k = 0 .. n-1 and t_n = stop, with
// n = ceil(span / sync). The runner hands over between components at these times, and the
// attitude shooting propagates over the same points, so it steps exactly as the run will.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace tidesurf {

class SyncGrid {
 public:
  SyncGrid(double start, double stop, double sync) : start_(start), stop_(stop), sync_(sync) {
    const double span = stop - start;
    if (!(span > 0)) return;  // an empty window has no interval
    if (!(sync > 0)) {        // no sync step: one interval over the whole window
      n_ = 1;
      return;
    }
    // The 1e-9 slack: a window of exactly k syncs is k intervals, not k + 1 (rounding).
    const double n = std::ceil(span / sync - 1e-9);
    n_ = n < 9e18 ? std::max(1L, static_cast<long>(n)) : std::numeric_limits<long>::max();
  }
  /// Number of sync intervals (0 for an empty window; LONG_MAX when it would overflow).
  long intervals() const { return n_; }
  /// t_k: start + k sync for k < intervals(), stop for k >= intervals() (the last interval may
  /// be shorter than sync).
  double time(long k) const { return k >= n_ ? stop_ : start_ + double(k) * sync_; }

 private:
  double start_, stop_, sync_;
  long n_ = 0;
};

}  // namespace tidesurf
