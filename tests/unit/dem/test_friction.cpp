// Tangential, rolling and twisting springs against rigid-body mechanics of one sphere on the
// floor (the floor is a contact with an infinite-mass, infinite-radius wall: R_r = R).
#include <gtest/gtest.h>

#include <cmath>

#include "components/dem/engine/dem_system.hpp"
#include "dem_test_util.hpp"
#include "framework/angles.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

namespace {
constexpr double kR = 0.1;    // m
constexpr double kG = 1.0;    // m/s^2: a strong field keeps these tests to a few thousand steps
constexpr double kRho = 3000; // kg/m^3

DemParams floor_params() {
  DemParams p = tidesurf::dem::testing::free_space_params(0.55, 0.1);
  p.floor = true;
  return p;
}

/// One sphere resting on the floor at its equilibrium overlap under |g| = kG, with g tilted
/// towards +x by `theta` (rad), reached by a linear ramp over `ramp` seconds. (A sudden tilt
/// is a step load: the springs overshoot to about twice the static load and may slip even
/// below the static limit; the bed protocol tilts slowly too.)
DemSystem sphere_on_floor(const DemParams& p, double theta, double ramp = 0.0) {
  DemSystem probe(p, {kR}, {Vec3(1, 1, kR)}, kRho);
  const double x0 = probe.mass(0) * kG / probe.k_n();
  DemSystem s(p, {kR}, {Vec3(1, 1, kR - x0)}, kRho);
  s.set_acceleration([theta, ramp](double t) {
    const double a = (ramp > 0 && t < ramp) ? theta * t / ramp : theta;
    return Vec3(kG * std::sin(a), 0.0, -kG * std::cos(a));
  });
  return s;
}
}  // namespace

// Incline: holding the sphere needs friction F = m g sin(theta) at the contact, whose torque
// R F about the centre must be balanced by the rolling couple, capped at mu_r beta R |F_n| =
// mu_r beta R m g cos(theta). So it stays iff tan(theta) <= mu_r beta = 0.735 (36.3 deg), as
// sliding needs tan(theta) > mu_s = 1 (45 deg). Above, it rolls without slipping with
// a = (5/7) g (sin(theta) - mu_r beta cos(theta)) (from m a = m g sin - F and
// I a / R = R F - M_r with I = 2/5 m R^2).
TEST(DemFriction, InclineHoldsBelowRollingCapAndRollsAbove) {
  const DemParams p = floor_params();
  const double theta_c = std::atan(p.mu_r * p.beta);
  {
    DemSystem s = sphere_on_floor(p, theta_c - deg_to_rad(2.0), 1.0);
    s.advance_to(1.5);
    const Vec3 held = s.displacement(0);
    // Only the elastic deflection of the springs: F/k_t + R M/k_r ~ 2e-4 + 1.1e-4 m.
    EXPECT_LT(held.norm(), 5e-4);
    s.advance_to(3.0);
    EXPECT_LT((s.displacement(0) - held).norm(), 1e-5);  // and it stays there
    EXPECT_LT(s.velocity(0).norm(), 1e-4);
  }
  {
    const double theta = theta_c + deg_to_rad(4.0);
    DemSystem s = sphere_on_floor(p, theta, 0.2);
    s.advance_to(0.4);
    const double t1 = s.time(), v1 = s.velocity(0).x();
    s.advance_to(2.0);
    const double t2 = s.time(), v2 = s.velocity(0).x();
    const double a = 5.0 / 7.0 * kG * (std::sin(theta) - p.mu_r * p.beta * std::cos(theta));
    EXPECT_NEAR((v2 - v1) / (t2 - t1), a, 0.02 * a);
    EXPECT_GT(s.displacement(0).x(), 0.1);
    EXPECT_NEAR(s.spin(0).y() * kR, s.velocity(0).x(), 1e-3 * s.velocity(0).x());  // no slip
  }
}

// Rolling on a flat floor: the rolling couple, capped at M = mu_r beta R m g, decelerates
// v = w R: m dv/dt = F, I dw/dt = -R F - M  =>  dv/dt = -M R/(I + m R^2) = -(5/7) mu_r beta g.
// (docs/design.md's cap mu_r beta R_r |F_n| with R_r = R for the floor; Zhang et al. 2017 write
// the same cap as a rolling force mu_r |F_n| acting at the lever beta R_r.)
TEST(DemFriction, RollingSphereDeceleratesAtFiveSeventhsMuRBetaG) {
  const DemParams p = floor_params();
  DemSystem s = sphere_on_floor(p, 0.0);
  const double v0 = 0.3;
  s.set_velocity(0, Vec3(v0, 0, 0));
  s.set_spin(0, Vec3(0, v0 / kR, 0));
  const double a = 5.0 / 7.0 * p.mu_r * p.beta * kG;  // 0.525 m/s^2: stops after 0.57 s
  s.advance_to(0.05);
  const double t1 = s.time(), v1 = s.velocity(0).x();
  s.advance_to(0.45);
  const double t2 = s.time(), v2 = s.velocity(0).x();
  const double measured = (v1 - v2) / (t2 - t1);
  EXPECT_NEAR(measured, a, 0.02 * a);
  // It stops near t = v0 / a and stays stopped: the wound rolling spring then releases
  // (a ~7 mm/s elastic rock-back, damped with an e-folding time ~0.15 s), so look 1 s later.
  s.advance_to(v0 / a + 1.0);
  EXPECT_LT(std::fabs(s.velocity(0).x()), 1e-3 * v0);
}

// Twisting: the couple about the floor normal is capped at mu_t mu_s beta R m g, a constant
// torque, so w_z falls linearly at mu_t mu_s beta R m g / I = mu_t mu_s beta g / (0.4 R).
TEST(DemFriction, SpinAboutNormalStopsAtTwistingCapRate) {
  const DemParams p = floor_params();
  DemSystem s = sphere_on_floor(p, 0.0);
  const double w0 = 20.0;
  s.set_spin(0, Vec3(0, 0, w0));
  const double alpha = p.mu_t * p.mu_s * p.beta * kG / (0.4 * kR);  // 22.75 rad/s^2
  s.advance_to(0.1);
  const double t1 = s.time(), w1 = s.spin(0).z();
  s.advance_to(0.8);
  const double t2 = s.time(), w2 = s.spin(0).z();
  EXPECT_NEAR((w1 - w2) / (t2 - t1), alpha, 0.01 * alpha);
  s.advance_to(w0 / alpha + 1.0);  // predicted stop at 0.879 s, then the spring's rock-back decays
  EXPECT_LT(std::fabs(s.spin(0).z()), 1e-3 * w0);
  EXPECT_LT(s.displacement(0).norm(), 1e-6);  // pure twist: the centre does not move
}

// Coulomb sliding: a non-spinning sphere launched on the floor slides, friction mu_s m g
// decelerates it and spins it up until w R = v; then it rolls (the textbook 5/7 v0 result,
// reduced afterwards only by rolling resistance). Checks the tangential spring, its cap and
// the lever torque.
TEST(DemFriction, SlidingSphereReachesRollingAtFiveSevenths) {
  DemParams p = floor_params();
  p.mu_s = 0.2;
  p.mu_r = 0.0;
  DemSystem s = sphere_on_floor(p, 0.0);
  const double v0 = 0.5;
  s.set_velocity(0, Vec3(v0, 0, 0));
  // Sliding lasts 2 v0 / (7 mu_s g) = 0.714 s; decelerating at mu_s g meanwhile.
  s.advance_to(0.2);
  EXPECT_NEAR(s.velocity(0).x(), v0 - p.mu_s * kG * s.time(), 0.01 * v0);
  s.advance_to(1.0);
  EXPECT_NEAR(s.velocity(0).x(), 5.0 / 7.0 * v0, 0.005 * v0);
  EXPECT_NEAR(s.spin(0).y() * kR, s.velocity(0).x(), 1e-3 * v0);
}
