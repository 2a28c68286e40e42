// The body family's channel: the shape and its mass properties, read by every family that
// depends on body. Static data travel as shared pointers to const (computed once, never copied
// per read). Body depends on no other family.
#pragma once

#include <memory>

#include "components/body/mass_properties.hpp"
#include "framework/channel.hpp"

namespace tidesurf {

using BodyModelPtr = std::shared_ptr<const BodyModel>;
TIDESURF_CHANNEL_TYPE(BodyModelPtr, "BodyModel");

namespace channels {
inline constexpr Channel<BodyModelPtr> body_model{
    "body.model", "-",
    "Mesh in the body frame, mass, inertia (body frame), facet centroids, outward normals, areas"};
}  // namespace channels

}  // namespace tidesurf
