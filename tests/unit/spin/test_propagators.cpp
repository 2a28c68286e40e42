// CVODE and RK4 rotation propagators against the torque-free analytic solution, conservation
// laws, each other under Earth's torque during the flyby, and their failure behaviour.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <memory>

#include "components/spin/attitude.hpp"
#include "components/spin/cvode_propagator.hpp"
#include "components/spin/rk4_propagator.hpp"
#include "flyby_fixture.hpp"
#include "framework/angles.hpp"

using namespace tidesurf;

namespace {
constexpr double kPi = constants::pi;
constexpr double kHour = 3600.0;

// Torque-free axisymmetric body I = diag(I, I, I3). With L_in = q0^-1 L_b0 (inertial,
// constant) and lambda = (1 - I3/I) w3, the body -> inertial attitude is
//   p(t) = exp(L_in t / I) (x) p0 (x) exp(lambda t z_hat)
// (differentiate: p_dot = 1/2 p (x) [0, L_b/I + lambda z_hat] = 1/2 p (x) [0, w]), hence
//   q(t) = exp(-lambda t z_hat) (x) q0 (x) exp(-L_in t / I),
//   w(t) = Rz(-lambda t) w0 (the transverse spin circles backwards in the body frame).
struct AxisymmetricSolution {
  double I, I3;
  Quat q0;
  Vec3 w0;
  Quat q(double t) const {
    const Vec3 Lb(I * w0.x(), I * w0.y(), I3 * w0.z());
    const Vec3 Lin = q0.conjugate() * Lb;
    const double lambda = (1.0 - I3 / I) * w0.z();
    return quat_exp(Vec3(0, 0, -lambda * t)) * q0 * quat_exp(-Lin * t / I);
  }
  Vec3 w(double t) const {
    const double lambda = (1.0 - I3 / I) * w0.z();
    return Eigen::AngleAxisd(-lambda * t, Vec3::UnitZ()) * w0;
  }
};

RigidBodyModel apophis_model(const test::Hyperbola& h) {
  // Principal-moment ratios of Apophis from Pravec et al. (2014): I_a/I_c = 0.61,
  // I_b/I_c = 0.965 (only ratios enter Euler's equations); scale ~ 1e17 kg m^2.
  const Mat3 I = Vec3(0.61, 0.965, 1.0).asDiagonal() * 1e17;
  return RigidBodyModel(I, [h](double t) { return h.earth(t); }, h.gm);
}
}  // namespace

TEST(CvodePropagator, AxisymmetricTorqueFreeMatchesAnalytic) {
  // Oblate body (z largest), 6 h spin period, 40 deg between w and the symmetry axis: over the
  // 6 h window the attitude turns ~2 pi and the body-frame w circles by lambda t ~ 0.4 rad.
  // The Adams error grows ~ rtol x (angle swept): rtol 1e-12 leaves a margin of ~100 under
  // the 1e-9 rad asked for; the dense output between steps is held to the same bound.
  AxisymmetricSolution an{0.8, 1.0, Quat(0.9, 0.1, -0.3, 0.2).normalized(), Vec3::Zero()};
  const double W = 2 * kPi / (6 * kHour);
  an.w0 = W * Vec3(std::sin(deg_to_rad(40)), 0.0, std::cos(deg_to_rad(40)));
  RigidBodyModel model(Vec3(an.I, an.I, an.I3).asDiagonal(), {});
  for (bool exact : {true, false}) {
  CvodeOptions o;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  o.exact_sync_points = exact;
  CvodePropagator p(model, o);
  p.initialize(0.0, an.q0, an.w0);
  double worst_q = 0.0, worst_w = 0.0;
  for (int k = 1; k <= 360; ++k) {  // 60 s sync intervals, as the runner would use
    p.advance_to(60.0 * k);
    for (double t : {60.0 * k - 37.3, 60.0 * k}) {  // a point inside and the sync point
      const SpinState s = p.at(t);
      worst_q = std::max(worst_q, attitude_angle(an.q(t), s.q));
      worst_w = std::max(worst_w, (s.w - an.w(t)).norm() / W);
    }
  }
  RecordProperty("worst_attitude_error_rad", std::to_string(worst_q));
  std::printf("  axisymmetric (%s): worst attitude error %.3g rad, omega %.3g (relative), %zu steps\n",
              p.describe().c_str(), worst_q, worst_w, p.steps());
  EXPECT_LT(worst_q, 1e-9);
  EXPECT_LT(worst_w, 1e-9);
  EXPECT_EQ(p.span().second, 6 * kHour);
  // omega_dot from Euler's equations equals the analytic derivative of w(t).
  const double lambda = (1.0 - an.I3 / an.I) * an.w0.z();
  const Vec3 wd_an = Vec3(0, 0, -lambda).cross(an.w(1000.0));
  EXPECT_LT((p.at(1000.0).w_dot - wd_an).norm(), 1e-8 * wd_an.norm());
  }
}

TEST(CvodePropagator, TriaxialTorqueFreeConservesEnergyAndMomentum) {
  // Apophis-like triaxial body, near the separatrix-free short-axis regime. Energy and the
  // inertial angular momentum are invariants of the exact flow; the integrator keeps them to
  // ~ rtol x (number of periods): measured ~3 rtol for L over 6 h at a 3 h period; allowed 10 rtol.
  const Mat3 I = Vec3(0.61, 0.965, 1.0).asDiagonal();
  RigidBodyModel model(I, {});
  for (double rtol : {1e-8, 1e-10}) {
    CvodeOptions o;
    o.rtol = rtol;
    o.atol = rtol * 1e-2;
    CvodePropagator p(model, o);
    const double W = 2 * kPi / (3 * kHour);
    const Vec3 w0 = W * Vec3(0.3, 0.4, 0.85).normalized();
    const Quat q0 = Quat(0.3, -0.5, 0.2, 0.6).normalized();
    p.initialize(0.0, q0, w0);
    p.advance_to(6 * kHour);
    const double E0 = 0.5 * w0.dot(I * w0);
    const Vec3 L0 = q0.conjugate() * (I * w0);
    double dE = 0, dL = 0;
    for (double t = 0; t <= 6 * kHour; t += 321.0) {
      const SpinState s = p.at(t);
      dE = std::max(dE, std::abs(0.5 * s.w.dot(I * s.w) - E0) / E0);
      dL = std::max(dL, (s.q.conjugate() * (I * s.w) - L0).norm() / L0.norm());
    }
    std::printf("  triaxial rtol %g: max relative drift E %.3g, L %.3g\n", rtol, dE, dL);
    EXPECT_LT(dE, 10 * rtol) << "rtol " << rtol;
    EXPECT_LT(dL, 10 * rtol) << "rtol " << rtol;
  }
}

TEST(Propagators, CvodeAndRk4AgreeAtPerigeeUnderEarthTorque) {
  // Apophis-like body, 30.6 h principal spin about z (plus a 10 % tilt so the torque has
  // something to work on), Earth on the 2029 hyperbola; window -3 h .. perigee.
  // RK4 at 0.1 s: error ~ (W h)^4 ~ 1e-20 per step, far below 1e-6; CVODE at 1e-12 likewise.
  const test::Hyperbola h;
  const RigidBodyModel model = apophis_model(h);
  const double W = 2 * kPi / (30.6 * kHour);
  const Vec3 w0 = W * Vec3(0.1, 0.0, 1.0).normalized();
  const Quat q0 = Quat(0.7, 0.2, -0.4, 0.1).normalized();
  CvodeOptions o;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  o.max_step = 60.0;
  CvodePropagator cv(model, o);
  Rk4Propagator rk(model, {0.1});
  cv.initialize(-3 * kHour, q0, w0);
  rk.initialize(-3 * kHour, q0, w0);
  for (double t = -3 * kHour + 60.0; t <= 1e-9; t += 60.0) {
    cv.advance_to(t);
    rk.advance_to(t);
  }
  const SpinState a = cv.at(0.0), b = rk.at(0.0);
  EXPECT_EQ(cv.span().second, 0.0);
  std::printf("  perigee: |cvode - rk4| = %.3g rad (cvode %zu steps, rk4 %zu)\n",
              attitude_angle(a.q, b.q), cv.steps(), rk.steps());
  EXPECT_LT(attitude_angle(a.q, b.q), 1e-6);
  EXPECT_LT((a.w - b.w).norm(), 1e-6 * W);
  // The torque is really acting: the torque-free run ends measurably elsewhere.
  CvodePropagator free_run(RigidBodyModel(model.inertia(), {}), o);
  free_run.initialize(-3 * kHour, q0, w0);
  free_run.advance_to(0.0);
  EXPECT_GT(attitude_angle(free_run.at(0.0).q, a.q), 1e-4);
  // Dense omega_dot is the model's, and matches a difference quotient of omega.
  const double dt = 1.0;
  const Vec3 fd = (cv.at(-600.0 + dt).w - cv.at(-600.0 - dt).w) / (2 * dt);
  EXPECT_LT((fd - cv.at(-600.0).w_dot).norm(), 1e-6 * cv.at(-600.0).w_dot.norm());
}

TEST(CvodePropagator, TooFewStepsFailsWithClearMessage) {
  const test::Hyperbola h;
  CvodeOptions o;
  o.max_num_steps = 5;
  CvodePropagator p(apophis_model(h), o);
  p.initialize(-3 * kHour, Quat::Identity(), Vec3(0, 0, 5.7e-5));
  try {
    p.advance_to(3 * kHour);
    FAIL() << "expected a SpinError";
  } catch (const SpinError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("CV_TOO_MUCH_WORK"), std::string::npos) << m;
    EXPECT_NE(m.find("max_num_steps = 5"), std::string::npos) << m;
    EXPECT_NE(m.find("raise max_num_steps"), std::string::npos) << m;
  }
}

TEST(CvodePropagator, BadEphemerisFailsWithReason) {
  // Earth passing through the centre of mass: non-finite torque, reported, not integrated.
  RigidBodyModel model(Vec3(0.6, 0.9, 1.0).asDiagonal(), [](double t) { return Vec3(t, 1e-3 * t, 0); });
  CvodeOptions o;
  o.max_num_steps = 20000;  // it would grind toward the singularity; fail fast
  CvodePropagator p(model, o);
  p.initialize(-100.0, Quat::Identity(), Vec3(0, 0, 1e-4));
  try {
    p.advance_to(100.0);
    FAIL() << "expected a SpinError";
  } catch (const SpinError& e) {
    std::printf("  message: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("spin.cvode: CV_"), std::string::npos) << e.what();
  }
}

TEST(Propagators, ReadingOutsideTheSpanIsAnError) {
  RigidBodyModel model(Mat3::Identity(), {});
  CvodePropagator cv(model, {});
  Rk4Propagator rk(model, {1.0});
  for (SpinPropagator* p : {static_cast<SpinPropagator*>(&cv), static_cast<SpinPropagator*>(&rk)}) {
    EXPECT_THROW(p->advance_to(1.0), SpinError) << p->describe() << ": before initialize()";
    p->initialize(0.0, Quat::Identity(), Vec3(0, 0, 1e-4));
    p->advance_to(100.0);
    const std::size_t steps = p->steps();
    p->advance_to(100.0);  // the span's end again: nothing to do
    EXPECT_EQ(p->steps(), steps) << p->describe();
    EXPECT_THROW(p->advance_to(std::nan("")), SpinError) << p->describe();
    EXPECT_NO_THROW(p->at(100.0));
    EXPECT_THROW(p->at(100.5), SpinError) << p->describe();
    EXPECT_THROW(p->at(-1.0), SpinError) << p->describe();
    EXPECT_THROW(p->advance_to(50.0), SpinError) << p->describe();
  }
  EXPECT_THROW(Rk4Propagator(model, {0.0}), std::invalid_argument);
  CvodeOptions bad;
  bad.rtol = -1;
  EXPECT_THROW(CvodePropagator(model, bad), std::invalid_argument);
}

TEST(Rk4Propagator, FourthOrderConvergence) {
  // Triaxial torque-free over 2 h against CVODE at 1e-13: halving the step must cut the error
  // by ~16 (order 4; accept 3.6..4.4 measured order).
  const Mat3 I = Vec3(0.61, 0.965, 1.0).asDiagonal();
  RigidBodyModel model(I, {});
  const Vec3 w0 = 2 * kPi / (1 * kHour) * Vec3(0.3, 0.4, 0.85).normalized();
  const Quat q0 = Quat::Identity();
  CvodeOptions o;
  o.rtol = 1e-13;
  o.atol = 1e-15;
  CvodePropagator ref(model, o);
  ref.initialize(0, q0, w0);
  ref.advance_to(2 * kHour);
  double err[2];
  const double steps[2] = {60.0, 30.0};
  for (int i = 0; i < 2; ++i) {
    Rk4Propagator rk(model, {steps[i]});
    rk.initialize(0, q0, w0);
    rk.advance_to(2 * kHour);
    err[i] = attitude_angle(ref.at(2 * kHour).q, rk.at(2 * kHour).q);
  }
  const double order = std::log2(err[0] / err[1]);
  EXPECT_NEAR(order, 4.0, 0.4) << err[0] << " " << err[1];
}
