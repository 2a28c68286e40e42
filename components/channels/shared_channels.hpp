// The channels read across the family graph: produced by one family and read by families that
// may not include it (spin and surface read Earth's; surface and output read the spin's and the
// gravity's facet fields; output reads the study's, whose family depends on output). Declared
// here rather than with their producers, so that reading a channel adds no family edge or
// cycle. Values are framework types only: this family includes no other.
#pragma once

#include "framework/channel.hpp"

namespace tidesurf::channels {

// Produced by every ephemeris (components/ephemeris).
inline constexpr Channel<Vec3> earth_position{
    "earth.position", "m", "Earth's centre relative to the asteroid's centre, inertial frame", {"x_m", "y_m", "z_m"}};
inline constexpr Channel<Vec3> earth_velocity{
    "earth.velocity", "m/s", "Earth's velocity relative to the asteroid, inertial frame", {"vx_mps", "vy_mps", "vz_mps"}};
inline constexpr Channel<double> earth_distance{"earth.distance", "m", "|earth.position|", {"distance_m"}};
inline constexpr Channel<double> earth_gm{
    "earth.gm", "m^3/s^2", "Earth's GM (constant), for the tide and the torque", {"gm_m3ps2"}};

// Produced by every spin propagator (components/spin).
inline constexpr Channel<Quat> body_attitude{
    "body.attitude", "1", "Attitude quaternion inertial -> body (v_body = q v_inertial), scalar first",
    {"q0", "q1", "q2", "q3"}};
inline constexpr Channel<Vec3> body_omega{
    "body.omega", "rad/s", "Angular velocity, body frame", {"wx_radps", "wy_radps", "wz_radps"}};
inline constexpr Channel<Vec3> body_omega_dot{
    "body.omega_dot", "rad/s^2", "Angular acceleration, body frame", {"wdx_radps2", "wdy_radps2", "wdz_radps2"}};
inline constexpr Channel<double> body_spin_period{
    "body.spin_period", "s", "Instantaneous spin period 2 pi / |omega|", {"period_s"}};

// Produced by every gravity model (components/gravity; its field, of gravity's own type, is in
// gravity_channels.hpp).
inline constexpr Channel<FacetField<Vec3>> surface_gravity{
    "surface.gravity", "m/s^2", "Self-gravity acceleration at each facet centroid (a = grad U)",
    {"gx_mps2", "gy_mps2", "gz_mps2"}};
inline constexpr Channel<FacetField<double>> surface_potential{
    "surface.potential", "m^2/s^2", "Gravitational potential U > 0 at each facet centroid", {"potential_m2ps2"}};

// Produced by the resurfacing study (components/resurfacing).
inline constexpr Channel<FacetField<double>> surface_expected_resurfacing{
    "surface.expected_resurfacing", "%",
    "Expected resurfaced fraction of each facet (a single run; NaN in a sweep's cases, whose maps follow the last "
    "case)"};
inline constexpr Channel<FacetField<double>> surface_slope_class{
    "surface.slope_class", "1", "Slope class per facet: 0 low (< 15 deg), 1 mid, 2 high (> 30 deg); -1 lofting"};

}  // namespace tidesurf::channels
