// Effective acceleration felt by a grain at rest on the rotating surface, and the slope it
// makes with the local surface (docs/design.md, Effective surface acceleration). Header-only.
//
//   a_net = a_g + a_t - w_dot x r - w x (w x r)
// (Euler term and centrifugal term; Coriolis is zero for grains at rest in the body frame).
// The centrifugal term -w x (w x r) = w^2 r_perp points away from the spin axis.
//   slope theta = acos(-n_hat . a_net_hat), n_hat the outward unit facet normal;
//   n_hat . a_net > 0 (the net acceleration pulls grains off the surface) is "lofting".
#pragma once

#include <cmath>
#include <cstddef>

#include "framework/math.hpp"

namespace tidesurf {

/// Rotational (non-inertial) acceleration of a point fixed in the body: -w_dot x r - w x (w x r).
inline Vec3 rotational_acceleration(const Vec3& w, const Vec3& w_dot, const Vec3& r) {
  return -w_dot.cross(r) - w.cross(w.cross(r));
}

/// a_net = a_g + a_t - w_dot x r - w x (w x r), all in the body frame (m/s^2).
inline Vec3 effective_acceleration(const Vec3& a_gravity, const Vec3& a_tide, const Vec3& w,
                                   const Vec3& w_dot, const Vec3& r) {
  return a_gravity + a_tide + rotational_acceleration(w, w_dot, r);
}

/// The slope convention, once: the angle between the inward normal and the acceleration, from
/// the acceleration's magnitude along the surface and its component into it. atan2 rather than
/// acos(-n . a_hat): the same angle, but exact to rounding near 0 and pi, where acos(1 - d) ~
/// sqrt(2 d) turns one ulp into 1e-8 rad, and needing no clamp. > pi/2 exactly when lofting.
inline double slope_angle(double along_surface, double into_surface) {
  return std::atan2(along_surface, into_surface);
}

struct FacetSlope {
  double slope = 0.0;    ///< rad, in [0, pi]; > pi/2 exactly when lofting
  bool lofting = false;  ///< n_hat . a_net > 0
};

/// Slope of a facet with outward unit normal n under net acceleration a_net.
/// A zero a_net (free fall exactly balanced) has no direction: reported as lofting with slope
/// NaN, since grains there are not held on the surface either.
inline FacetSlope facet_slope(const Vec3& n_hat, const Vec3& a_net) {
  const double a = a_net.norm();
  if (!(a > 0.0)) return {std::nan(""), true};
  const double c = -n_hat.dot(a_net);
  return {slope_angle(n_hat.cross(a_net).norm(), c), c < 0.0};
}

/// Batch form over plain arrays (one entry per facet): centroids r, outward unit normals n,
/// self-gravity a_g and tide a_t at the centroids; spin state w, w_dot. Writes a_net and the
/// slopes. Hot loop over contiguous arrays; the caller owns all storage.
inline void effective_acceleration_field(std::size_t n_facets, const Vec3* r, const Vec3* n,
                                         const Vec3* a_g, const Vec3* a_t, const Vec3& w,
                                         const Vec3& w_dot, Vec3* a_net, FacetSlope* slope) {
  for (std::size_t i = 0; i < n_facets; ++i) {
    a_net[i] = effective_acceleration(a_g[i], a_t[i], w, w_dot, r[i]);
    slope[i] = facet_slope(n[i], a_net[i]);
  }
}

}  // namespace tidesurf
