// The gravity family's own channel: the field, computed once and shared. Its facet fields
// (surface.gravity, surface.potential) are read by families that do not depend on gravity, so
// their descriptors are in components/channels/shared_channels.hpp.
#pragma once

#include <memory>

#include "components/gravity/gravity_field.hpp"
#include "framework/channel.hpp"

namespace tidesurf {

using GravityFieldPtr = std::shared_ptr<const GravityField>;
TIDESURF_CHANNEL_TYPE(GravityFieldPtr, "GravityField");

namespace channels {
inline constexpr Channel<GravityFieldPtr> body_gravity_field{
    "body.gravity_field", "-", "The field, evaluable at any body-frame point"};
}  // namespace channels

}  // namespace tidesurf
