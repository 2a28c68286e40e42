// The surface family's channels: the net acceleration, the slopes and their statistics, read by
// surface's own components and by the families that depend on surface (dem, output,
// resurfacing).
#pragma once

#include <memory>

#include "components/surface/slope_statistics.hpp"
#include "framework/channel.hpp"

namespace tidesurf {

/// Live accumulator of per-facet slope statistics; complete once its producer has finalised.
using SlopeStatisticsPtr = std::shared_ptr<const SlopeStatistics>;
TIDESURF_CHANNEL_TYPE(SlopeStatisticsPtr, "SlopeStatistics");

namespace channels {
inline constexpr Channel<FacetField<Vec3>> surface_acceleration{
    "surface.acceleration", "m/s^2", "Net acceleration at each facet centroid, body frame"};
inline constexpr Channel<FacetField<double>> surface_slope{
    "surface.slope", "rad", "Slope of each facet (NaN where lofting)"};
inline constexpr Channel<SlopeStatisticsPtr> surface_slope_stats{
    "surface.slope_stats", "-",
    "Per-facet slope statistics over the window so far: initial slope, maximum change and its time, extremes, "
    "lofting"};
inline constexpr Channel<FacetField<double>> surface_regional_slope{
    "surface.regional_slope", "rad", "Area-weighted mean slope over each facet's k-ring"};
inline constexpr Channel<FacetField<double>> surface_ring_area{
    "surface.ring_area", "m^2", "Area of each facet's k-ring"};
}  // namespace channels

}  // namespace tidesurf
