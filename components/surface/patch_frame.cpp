#include "components/surface/patch_frame.hpp"

namespace tidesurf {

PatchFrame patch_frame(const Vec3& n_in, const Vec3& a) {
  PatchFrame f;
  f.z = n_in.normalized();
  Vec3 tan = a - a.dot(f.z) * f.z;
  if (!(tan.norm() > 1e-12 * a.norm())) {
    // Flat facet (or a_net = 0): no downslope direction. Use the body axis least aligned with
    // the normal, projected on the facet plane: deterministic and well conditioned.
    int k = 0;
    for (int j = 1; j < 3; ++j)
      if (std::abs(f.z[j]) < std::abs(f.z[k])) k = j;
    const Vec3 e = Vec3::Unit(k);
    tan = e - e.dot(f.z) * f.z;
  }
  f.x = tan.normalized();
  f.y = f.z.cross(f.x);
  return f;
}

}  // namespace tidesurf
