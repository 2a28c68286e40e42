// Per-facet slope statistics over an encounter window, accumulated one time sample at a time
// (so a run never has to hold the whole slope history in memory). Header-only.
//
// docs/design.md: slope variation dtheta(t) = theta(t) - theta(t_start); the maximum slope change
// of a facet is the signed dtheta of largest magnitude in the window; lofting samples
// (n . a_net > 0) are reported as lofting, not as slopes.
// Policy for lofting samples (documented in docs/spin.md): they set `lofting_ever` and are
// counted, but do not enter the slope min/max/change statistics. A facet lofting at the first
// sample has no initial slope: its first non-lofting sample becomes the reference
// (`t_initial` says when), so its variations are still measured from a real slope.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/surface/effective_acceleration.hpp"

namespace tidesurf {

struct FacetSlopeSummary {
  double initial_slope = std::nan("");  ///< rad, first non-lofting sample
  double t_initial = std::nan("");      ///< s, time of that sample
  double variation = std::nan("");      ///< rad, latest slope minus initial slope
  double max_change = 0.0;              ///< rad, signed dtheta of largest |dtheta|
  double t_max_change = std::nan("");   ///< s, when max_change occurred
  double min_slope = std::nan("");      ///< rad
  double max_slope = std::nan("");      ///< rad
  bool lofting_ever = false;
  std::size_t lofting_samples = 0;
};

class SlopeStatistics {
 public:
  explicit SlopeStatistics(std::size_t n_facets) : s_(n_facets) {}

  std::size_t size() const { return s_.size(); }
  std::size_t samples() const { return n_samples_; }

  /// Feed one time sample: one FacetSlope per facet, times strictly increasing.
  void add(double t, const std::vector<FacetSlope>& slopes) {
    if (slopes.size() != s_.size())
      throw std::invalid_argument("SlopeStatistics::add: got " + std::to_string(slopes.size()) +
                                  " facet slopes, expected " + std::to_string(s_.size()));
    if (n_samples_ > 0 && !(t > t_last_))
      throw std::invalid_argument("SlopeStatistics::add: time " + std::to_string(t) +
                                  " s is not after the previous sample at " +
                                  std::to_string(t_last_) + " s");
    for (std::size_t i = 0; i < s_.size(); ++i) add_one(s_[i], t, slopes[i]);
    t_last_ = t;
    ++n_samples_;
  }

  const FacetSlopeSummary& operator[](std::size_t i) const { return s_[i]; }
  const std::vector<FacetSlopeSummary>& summaries() const { return s_; }

 private:
  static void add_one(FacetSlopeSummary& f, double t, const FacetSlope& x) {
    if (x.lofting || !std::isfinite(x.slope)) {
      f.lofting_ever = true;
      ++f.lofting_samples;
      return;
    }
    if (std::isnan(f.initial_slope)) {
      f.initial_slope = x.slope;
      f.t_initial = t;
      f.min_slope = f.max_slope = x.slope;
      f.variation = 0.0;
      f.t_max_change = t;
      return;
    }
    const double d = x.slope - f.initial_slope;
    f.variation = d;
    if (std::abs(d) > std::abs(f.max_change)) {
      f.max_change = d;
      f.t_max_change = t;
    }
    if (x.slope < f.min_slope) f.min_slope = x.slope;
    if (x.slope > f.max_slope) f.max_slope = x.slope;
  }

  std::vector<FacetSlopeSummary> s_;
  double t_last_ = -std::numeric_limits<double>::infinity();
  std::size_t n_samples_ = 0;
};

}  // namespace tidesurf
