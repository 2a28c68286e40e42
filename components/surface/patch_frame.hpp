// A facet's local patch frame and the slope of an acceleration in it: the convention shared by
// the tape (output.tape), the DEM patch (tilt, tilted-bed reuse, facet choice) and the response
// table. Rules of the frame in tape_format.hpp's file comment.
#pragma once

#include <cmath>

#include "components/surface/effective_acceleration.hpp"
#include "framework/math.hpp"

namespace tidesurf {

/// A facet's local patch frame: unit axes in body-frame components.
struct PatchFrame {
  Vec3 x = Vec3::UnitX();
  Vec3 y = Vec3::UnitY();
  Vec3 z = Vec3::UnitZ();
  /// Body-frame vector -> patch-frame components.
  Vec3 to_patch(const Vec3& v) const { return {x.dot(v), y.dot(v), z.dot(v)}; }
  /// Patch-frame components -> body-frame vector.
  Vec3 to_body(const Vec3& p) const { return p.x() * x + p.y() * y + p.z() * z; }
};

/// The patch frame of a facet with outward unit normal n and net acceleration a_net0 at the
/// window start (z = n, x = initial downslope, y = z x x).
PatchFrame patch_frame(const Vec3& n, const Vec3& a_net0);

/// Slope (rad, in [0, pi]) of a patch-frame acceleration: its angle from the inward normal -z,
/// the same angle as facet_slope of the body-frame vector (slope_angle of both).
inline double patch_slope(const Vec3& a_patch) {
  return slope_angle(std::hypot(a_patch.x(), a_patch.y()), -a_patch.z());
}

}  // namespace tidesurf
