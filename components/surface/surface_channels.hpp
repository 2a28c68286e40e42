// Channel value type of the surface family: the per-facet slope statistics.
#pragma once

#include <memory>

#include "components/surface/slope_statistics.hpp"
#include "framework/bus.hpp"

namespace tidesurf {

/// Live accumulator of per-facet slope statistics; complete once its producer has finalised.
using SlopeStatisticsPtr = std::shared_ptr<const SlopeStatistics>;
TIDESURF_CHANNEL_TYPE(SlopeStatisticsPtr, "SlopeStatistics");

}  // namespace tidesurf
