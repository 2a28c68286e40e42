// Named encounter orientations, the shooting method that meets them, and random attitudes.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "components/spin/attitude.hpp"
#include "components/spin/cvode_propagator.hpp"
#include "components/spin/encounter_orientation.hpp"
#include "components/spin/rk4_propagator.hpp"
#include "flyby_fixture.hpp"

using namespace tidesurf;

namespace {
constexpr double kPi = constants::pi;
constexpr double kHour = 3600.0;
RigidBodyModel apophis_model(const test::Hyperbola& h) {
  return RigidBodyModel(Vec3(0.61, 0.965, 1.0).asDiagonal() * 1e17,
                        [h](double t) { return h.earth(t); }, h.gm);
}
}  // namespace

TEST(EncounterOrientation, TargetPutsEarthOnTheChosenAxis) {
  const test::Hyperbola h;
  const Vec3 R = h.earth(0.0), V = h.earth_velocity(0.0);
  const Vec3 hh = R.cross(V).normalized(), Rh = R.normalized();
  for (const char* name : {"+x", "y", "+z", "-x", "-Y", "-z"}) {
    const EncounterAxis ax = parse_encounter_axis(name);
    const Quat q = encounter_target_attitude(ax, R, V);
    const Vec3 Rb = q * Rh, hb = q * hh;
    EXPECT_NEAR(Rb[ax.axis], ax.sign, 1e-15) << name;
    EXPECT_NEAR(hb[ax.axis == 2 ? 0 : 2], 1.0, 1e-15) << name;  // the pole convention
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
  }
  EXPECT_THROW(parse_encounter_axis("w"), std::invalid_argument);
  EXPECT_THROW(encounter_target_attitude({0, 1}, R, R * 2.0), std::invalid_argument);
}

TEST(EncounterOrientation, ShootingMeetsThePerigeeTargetInFewIterations) {
  // Earth's torque couples attitude and spin, so the start attitude is not a rigid
  // back-rotation of the target; Newton from the torque-free guess must get to 1e-10 rad in
  // about 3 iterations. CVODE at rtol 1e-13 keeps the map's noise well below 1e-10 rad.
  const test::Hyperbola h;
  const double W = 2 * kPi / (30.6 * kHour);
  const Vec3 w0 = W * Vec3(0.1, 0.0, 1.0).normalized();
  const Vec3 R = h.earth(0.0), V = h.earth_velocity(0.0);
  CvodeOptions o;
  o.rtol = 1e-13;
  o.atol = 1e-15;
  o.max_step = 60.0;
  CvodePropagator cv(apophis_model(h), o);
  for (const char* name : {"+x", "+y", "+z"}) {
    const Quat target = encounter_target_attitude(parse_encounter_axis(name), R, V);
    ShootingOptions so;
    so.sync_interval = 60.0;
    const ShootingResult res = shoot_start_attitude(cv, -3 * kHour, 0.0, target, w0, so);
    std::printf("  %s: %d Newton iterations, residual history:", name, res.iterations);
    for (double r : res.history) std::printf(" %.2e", r);
    std::printf("\n");
    EXPECT_LT(res.residual, 1e-10);
    EXPECT_LE(res.iterations, 4);
    // Independent check: a fresh run from the shot start attitude puts Earth on the axis.
    CvodePropagator check(apophis_model(h), o);
    check.initialize(-3 * kHour, res.q_start, w0);
    for (double t = -3 * kHour + 60; t <= 1e-9; t += 60) check.advance_to(t);
    const Vec3 Rb = check.at(0.0).q * R.normalized();
    const EncounterAxis ax = parse_encounter_axis(name);
    EXPECT_NEAR(Rb[ax.axis], 1.0, 1e-15);  // cos(1e-10) = 1 - 5e-21
    EXPECT_LT(attitude_angle(check.at(0.0).q, target), 1e-10);
  }
}

TEST(EncounterOrientation, ShootingWithRk4) {
  const test::Hyperbola h;
  const Vec3 w0(0, 0, 2 * kPi / (30.6 * kHour));
  const Quat target = encounter_target_attitude({0, 1}, h.earth(0.0), h.earth_velocity(0.0));
  Rk4Propagator rk(apophis_model(h), {20.0});  // deterministic map: no noise at all
  const ShootingResult res = shoot_start_attitude(rk, -3 * kHour, 0.0, target, w0);
  EXPECT_LT(res.residual, 1e-10);
  EXPECT_LE(res.iterations, 4);
}

TEST(RandomAttitude, ReproducibleAndUniformOnSO3) {
  EXPECT_EQ(random_attitude(42, 7).coeffs(), random_attitude(42, 7).coeffs());
  EXPECT_NE(random_attitude(42, 7).coeffs(), random_attitude(42, 8).coeffs());
  EXPECT_NE(random_attitude(42, 7).coeffs(), random_attitude(43, 7).coeffs());
  // Haar measure: E[R e] = 0 (each component has variance 1/3), E[trace R] = 0 (variance 1),
  // and R e_z falls in each octant with probability 1/8. N = 20000; bounds at ~4.5 sigma, and
  // chi-square (7 dof) below 24.3 (the 0.999 quantile). The seed is fixed, so the test is
  // deterministic; the bounds say the generator is not measurably non-uniform.
  const int N = 20000;
  Vec3 mean = Vec3::Zero();
  double trace = 0.0;
  std::array<int, 8> oct{};
  for (int i = 0; i < N; ++i) {
    const Quat q = random_attitude(2029, std::uint64_t(i));
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    const Mat3 Rm = q.toRotationMatrix();
    mean += Rm * Vec3::UnitX();
    trace += Rm.trace();
    const Vec3 z = Rm * Vec3::UnitZ();
    oct[(z.x() > 0) + 2 * (z.y() > 0) + 4 * (z.z() > 0)]++;
  }
  mean /= N;
  trace /= N;
  EXPECT_LT(mean.cwiseAbs().maxCoeff(), 4.5 * std::sqrt(1.0 / 3.0 / N));
  EXPECT_LT(std::abs(trace), 4.5 / std::sqrt(double(N)));
  double chi2 = 0.0;
  for (int c : oct) chi2 += (c - N / 8.0) * (c - N / 8.0) / (N / 8.0);
  EXPECT_LT(chi2, 24.3);
}

// Issue 18, class 6: a shooting that stalls above its tolerance throws its own type (the spin
// component retries on the type, not on the message's words) and carries the residuals.
TEST(EncounterOrientation, ShootingThatStallsThrowsShootingNotConverged) {
  const test::Hyperbola h;
  const Vec3 w0(0, 0, 2 * kPi / (30.6 * kHour));
  const Quat target = encounter_target_attitude({0, 1}, h.earth(0.0), h.earth_velocity(0.0));
  // One Newton iteration from the torque-free guess (off by ~4e-3 rad) cannot reach 1e-15 rad.
  CvodeOptions o;
  o.rtol = 1e-6;
  CvodePropagator cv(apophis_model(h), o);
  ShootingOptions so;
  so.tolerance = 1e-15;
  so.max_iterations = 1;
  try {
    shoot_start_attitude(cv, -3 * kHour, 0.0, target, w0, so);
    FAIL() << "expected ShootingNotConverged";
  } catch (const ShootingNotConverged& e) {
    EXPECT_EQ(e.history().size(), 2u);  // the guess and one iteration
    EXPECT_GT(e.history().back(), so.tolerance);
    EXPECT_LT(e.history().back(), e.history().front());
  }
  // An integrator failure is a SpinError but not a ShootingNotConverged.
  CvodeOptions starved = o;
  starved.max_num_steps = 1;
  starved.max_step = 1.0;
  CvodePropagator cv2(apophis_model(h), starved);
  try {
    shoot_start_attitude(cv2, -3 * kHour, 0.0, target, w0, so);
    FAIL() << "expected a SpinError";
  } catch (const ShootingNotConverged&) {
    FAIL() << "an integrator failure reported as a stalled shooting";
  } catch (const SpinError&) {
  }
}
