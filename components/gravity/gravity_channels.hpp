// Channel value type of the gravity family: the field, computed once and shared.
#pragma once

#include <memory>

#include "components/gravity/gravity_field.hpp"
#include "framework/bus.hpp"

namespace tidesurf {

using GravityFieldPtr = std::shared_ptr<const GravityField>;
TIDESURF_CHANNEL_TYPE(GravityFieldPtr, "GravityField");

}  // namespace tidesurf
