// Channel value type of the body family, shared by producers and consumers. Static data
// travel as shared pointers to const (computed once, never copied per read). The gravity
// field's and the slope statistics' types are their families' (gravity_channels.hpp,
// surface_channels.hpp), so that body depends on no other family.
#pragma once

#include <memory>

#include "components/body/mass_properties.hpp"
#include "framework/bus.hpp"

namespace tidesurf {

using BodyModelPtr = std::shared_ptr<const BodyModel>;
TIDESURF_CHANNEL_TYPE(BodyModelPtr, "BodyModel");

}  // namespace tidesurf
