// HyperbolaOrbit against the JPL close-approach numbers, conservation laws, and independent
// closed forms (hyperbolic Kepler equation and Barker's equation, both solved by bisection here).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "components/ephemeris/hyperbola_orbit.hpp"

using namespace tidesurf;

namespace {

constexpr double kGM = constants::GM_earth;  // m^3/s^2
constexpr double kQ = 38011.5e3;         // m
constexpr double kVinf = 5841.4;         // m/s
constexpr double kHour = 3600.0, kDay = 86400.0;

/// Independent perifocal position from M = e sinh H - H by bisection (no shared code with the
/// universal-variable solver): x = |a| (e - cosh H), y = |a| sqrt(e^2 - 1) sinh H.
Vec3 bisection_position(double q, double vinf, double gm, double t) {
  const double a = gm / (vinf * vinf);
  const double e = 1.0 + q * vinf * vinf / gm;
  const double M = std::sqrt(gm / (a * a * a)) * t;
  double lo = -80.0, hi = 80.0;
  for (int i = 0; i < 400; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (e * std::sinh(mid) - mid < M ? lo : hi) = mid;
  }
  const double H = 0.5 * (lo + hi);
  return Vec3(a * (e - std::cosh(H)), a * std::sqrt(e * e - 1.0) * std::sinh(H), 0.0);
}

/// Independent parabola: Barker's equation t = sqrt(2 q^3 / GM) (D + D^3/3), D = tan(nu/2),
/// by bisection; r = q (1 + D^2), x = q (1 - D^2), y = 2 q D.
Vec3 barker_position(double q, double gm, double t) {
  const double k = std::sqrt(2.0 * q * q * q / gm);
  double lo = -1e7, hi = 1e7;
  for (int i = 0; i < 2000; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (k * (mid + mid * mid * mid / 3.0) < t ? lo : hi) = mid;
  }
  const double D = 0.5 * (lo + hi);
  return Vec3(q * (1.0 - D * D), 2.0 * q * D, 0.0);
}

double energy(const StateVector& s, double gm) { return 0.5 * s.v.squaredNorm() - gm / s.r.norm(); }

}  // namespace

TEST(HyperbolaOrbit, PerigeeMatchesJplCloseApproach) {
  const HyperbolaOrbit orbit;  // defaults = Apophis 2029
  const StateVector s = orbit.state(0.0);
  // Distance: exactly q by construction; JPL prints 38,011.5 km.
  EXPECT_NEAR(s.r.norm() / 1e3, 38011.5, 0.05);
  // Speed: JPL prints 7.4225 km/s. Two-body with v_inf = 5.8414 exactly gives 7.42257; the
  // printed v_inf carries +-5e-5 km/s of rounding, which moves v_p by v_inf/v_p * 5e-5 = 4e-5,
  // plus v_p's own rounding 5e-5: 9e-5 km/s is the defensible tolerance.
  EXPECT_NEAR(s.v.norm() / 1e3, 7.4225, 9e-5);
  EXPECT_NEAR(orbit.perigee_speed(), std::sqrt(kVinf * kVinf + 2.0 * kGM / kQ), 1e-9);
  // e = 1 + q v_inf^2 / GM = 4.253952 (the data README prints 4.2539, truncated).
  EXPECT_NEAR(orbit.eccentricity(), 4.2539, 1e-4);
  // At perigee: r along perifocal x, v along perifocal y, radial velocity zero.
  EXPECT_NEAR(s.r.x(), kQ, 1e-6);
  EXPECT_EQ(s.r.y(), 0.0);
  EXPECT_EQ(s.v.x(), 0.0);
  // Acceleration = -GM r / r^3 (0.276 m/s^2 at perigee).
  EXPECT_NEAR(s.a.x(), -kGM / (kQ * kQ), 1e-15);
}

TEST(HyperbolaOrbit, EnergyAndAngularMomentumConstantForDays) {
  const HyperbolaOrbit orbit;
  const double e0 = 0.5 * kVinf * kVinf;
  const Vec3 h0 = orbit.angular_momentum();
  EXPECT_NEAR(h0.norm(), kQ * orbit.perigee_speed(), 1e-6);
  // |t| up to 5 days: v^2/2 - GM/r is a difference of O(1) terms (perigee: 27.5 vs 10.5 km^2/s^2),
  // and r x v at 5 days subtracts products ~100x larger than h; both stay near 1e-14 in double,
  // so 1e-12 relative leaves a wide margin.
  for (double t = -5 * kDay; t <= 5 * kDay; t += 997.0) {
    const StateVector s = orbit.state(t);
    EXPECT_NEAR(energy(s, kGM) / e0, 1.0, 1e-12) << "t = " << t;
    EXPECT_NEAR((s.r.cross(s.v) - h0).norm() / h0.norm(), 0.0, 1e-12) << "t = " << t;
  }
}

TEST(HyperbolaOrbit, DistanceAtOneAndThreeHoursMatchesClosedForm) {
  const HyperbolaOrbit orbit;
  for (double t : {-3 * kHour, -kHour, kHour, 3 * kHour}) {
    const Vec3 ref = bisection_position(kQ, kVinf, kGM, t);
    const StateVector s = orbit.state(t);
    // Two double-precision solutions of the same equation: agreement ~1e-15 relative of 8e7 m,
    // i.e. ~1e-7 m; 1e-4 m is a generous bound that would still catch any formula slip.
    EXPECT_NEAR((s.r - ref).norm(), 0.0, 1e-4) << "t = " << t;
    EXPECT_NEAR(s.r.norm(), ref.norm(), 1e-4);
  }
  // The printed numbers of the brief (to 1 km): 44,933 km at +-1 h and 80,309 km at +-3 h.
  EXPECT_NEAR(orbit.state(kHour).r.norm() / 1e3, 44933.0, 1.0);
  EXPECT_NEAR(orbit.state(-kHour).r.norm() / 1e3, 44933.0, 1.0);
  EXPECT_NEAR(orbit.state(3 * kHour).r.norm() / 1e3, 80309.0, 1.0);
  EXPECT_NEAR(orbit.state(-3 * kHour).r.norm() / 1e3, 80309.0, 1.0);
}

TEST(HyperbolaOrbit, VelocityAndAccelerationAreDerivatives) {
  HyperbolaParams p;
  p.inclination = 0.4;
  p.node = 1.1;
  p.arg_perigee = -0.7;
  const HyperbolaOrbit orbit(p);
  const double h = 1.0;  // s
  for (double t : {-20000.0, -3600.0, -60.0, 0.0, 45.0, 3600.0, 20000.0}) {
    const StateVector s = orbit.state(t);
    const Vec3 dr = (orbit.state(t + h).r - orbit.state(t - h).r) / (2 * h);
    const Vec3 dv = (orbit.state(t + h).v - orbit.state(t - h).v) / (2 * h);
    // Central difference: truncation |r'''| h^2 / 6 <= (0.28 m/s^2 / 5000 s) / 6 ~ 1e-5 m/s,
    // rounding eps |r| / h ~ 1e-8 m/s; so 1e-4 m/s (1e-8 of |v|). Acceleration: |r''''| h^2/6
    // ~ 1e-8 m/s^2 and rounding eps |v| / h ~ 1e-12, so 1e-7 m/s^2 (4e-7 of |a|).
    EXPECT_NEAR((dr - s.v).norm(), 0.0, 1e-4) << "t = " << t;
    EXPECT_NEAR((dv - s.a).norm(), 0.0, 1e-7) << "t = " << t;
  }
}

TEST(HyperbolaOrbit, OrientationConventionIsPinned) {
  const HyperbolaOrbit flat;
  // i = 90 deg: Rx(90) takes perifocal z to -y, so h points along inertial -y.
  HyperbolaParams p;
  p.inclination = constants::pi / 2;
  const HyperbolaOrbit polar(p);
  const StateVector s = polar.state(1234.0);
  const Vec3 h = s.r.cross(s.v).normalized();
  EXPECT_NEAR((h - Vec3(0, -1, 0)).norm(), 0.0, 1e-14);
  // node = 90 deg alone: perigee direction x -> y.
  HyperbolaParams pn;
  pn.node = constants::pi / 2;
  EXPECT_NEAR((HyperbolaOrbit(pn).state(0.0).r.normalized() - Vec3(0, 1, 0)).norm(), 0.0, 1e-15);
  // General angles: state = R * perifocal state, h along R's third column, perigee along its first.
  HyperbolaParams pg;
  pg.inclination = 0.5;
  pg.node = 2.0;
  pg.arg_perigee = 1.0;
  const HyperbolaOrbit gen(pg);
  const Mat3 R = gen.rotation();
  EXPECT_NEAR((R.transpose() * R - Mat3::Identity()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
  for (double t : {-5000.0, 0.0, 8000.0}) {
    const StateVector a = gen.state(t), b = flat.state(t);
    EXPECT_NEAR((a.r - R * b.r).norm(), 0.0, 1e-6);
    EXPECT_NEAR((a.v - R * b.v).norm(), 0.0, 1e-9);
    EXPECT_NEAR((a.r.cross(a.v).normalized() - R.col(2)).norm(), 0.0, 1e-14);
  }
  EXPECT_NEAR((gen.state(0.0).r.normalized() - R.col(0)).norm(), 0.0, 1e-15);
  // Classical 3-1-3 product, written out.
  const double cO = std::cos(2.0), sO = std::sin(2.0), ci = std::cos(0.5), si = std::sin(0.5),
               cw = std::cos(1.0), sw = std::sin(1.0);
  EXPECT_NEAR(R(0, 0), cO * cw - sO * sw * ci, 1e-15);
  EXPECT_NEAR(R(2, 0), sw * si, 1e-15);
  EXPECT_NEAR(R(2, 2), ci, 1e-15);
}

TEST(HyperbolaOrbit, ParabolaMatchesBarkerAndIsContinuousAcrossEOne) {
  HyperbolaParams p0;
  p0.v_inf = 0.0;
  const HyperbolaOrbit parabola(p0);
  EXPECT_EQ(parabola.eccentricity(), 1.0);
  for (double t : {-kDay, -kHour, 0.0, 600.0, 3 * kHour, 10 * kDay}) {
    const StateVector s = parabola.state(t);
    // Barker by bisection in double: ~1e-15 relative in D, amplified by <= 2 in r.
    const Vec3 ref = barker_position(kQ, kGM, t);
    EXPECT_NEAR((s.r - ref).norm() / ref.norm(), 0.0, 1e-13) << "t = " << t;
    // Parabolic energy is zero: compare to the size of the terms, GM/r.
    EXPECT_NEAR(energy(s, kGM) / (kGM / s.r.norm()), 0.0, 1e-14) << "t = " << t;
  }
  // v_inf = 1e-6 km/s: e - 1 = 9.5e-14. The position differs from the parabola at relative
  // order (e - 1) and x^2 = (chi v_inf)^2/GM, both < 1e-12 over 10 days; the result must be
  // that close (no catastrophic cancellation as e -> 1).
  HyperbolaParams p1;
  p1.v_inf = 1e-3;
  const HyperbolaOrbit near(p1);
  for (double t : {-10 * kDay, -kHour, 0.0, 1.0, kHour, 10 * kDay}) {
    const StateVector a = near.state(t), b = parabola.state(t);
    EXPECT_NEAR((a.r - b.r).norm() / b.r.norm(), 0.0, 1e-11) << "t = " << t;
    EXPECT_NEAR((a.v - b.v).norm() / b.v.norm(), 0.0, 1e-11) << "t = " << t;
  }
  // Monotone, smooth approach: the 3 h distance as v_inf -> 0 converges to the parabola's.
  const double r_par = parabola.state(3 * kHour).r.norm();
  double prev = 1e300;
  for (double v : {100.0, 10.0, 1.0, 0.1, 0.01}) {
    HyperbolaParams pv;
    pv.v_inf = v;
    const double d = std::abs(HyperbolaOrbit(pv).state(3 * kHour).r.norm() - r_par);
    EXPECT_LT(d, prev) << "v_inf = " << v;
    prev = d;
  }
  EXPECT_LT(prev, 1e-3);  // m, at v_inf = 1 cm/s
}

TEST(HyperbolaOrbit, SlowFlybyMatchesClosedForm) {
  HyperbolaParams p;
  p.v_inf = 300.0;  // e - 1 = 0.0086
  const HyperbolaOrbit orbit(p);
  const double e0 = 0.5 * p.v_inf * p.v_inf;
  for (double t : {-365.25 * kDay, -10 * kDay, -kHour, 0.0, 77.0, 3 * kHour, kDay, 365.25 * kDay}) {
    const StateVector s = orbit.state(t);
    const Vec3 ref = bisection_position(kQ, p.v_inf, kGM, t);
    // The bisection form |a|(e - cosh H) cancels near perigee (|a|/q = 116): ~1e-14 relative.
    EXPECT_NEAR((s.r - ref).norm() / ref.norm(), 0.0, 1e-12) << "t = " << t;
    // Energy is small here (45000 vs GM/q = 1e7 m^2/s^2 at perigee): compare to the terms.
    EXPECT_NEAR((energy(s, kGM) - e0) / (0.5 * s.v.squaredNorm() + kGM / s.r.norm()), 0.0, 1e-14);
  }
}

TEST(HyperbolaOrbit, LargeTimesConverge) {
  const HyperbolaOrbit orbit;
  const double e0 = 0.5 * kVinf * kVinf;
  for (double t : {10 * kDay, -10 * kDay, 365.25 * kDay, -365.25 * kDay, 1e11, -1e11}) {
    const StateVector s = orbit.state(t);
    const Vec3 ref = bisection_position(kQ, kVinf, kGM, t);
    EXPECT_NEAR((s.r - ref).norm() / ref.norm(), 0.0, 1e-13) << "t = " << t;
    EXPECT_NEAR(energy(s, kGM) / e0, 1.0, 1e-12) << "t = " << t;
    // r x v at 1 year subtracts products 4000x larger than h: 1e-10 relative (3000 years: 1e-6).
    const double tol = std::abs(t) > 1e9 ? 1e-6 : 1e-10;
    EXPECT_NEAR((s.r.cross(s.v) - orbit.angular_momentum()).norm() / orbit.angular_momentum().norm(), 0.0, tol);
    // Far from perigee the speed tends to v_inf.
    if (std::abs(t) >= 365.25 * kDay) {
      EXPECT_NEAR(s.v.norm() / kVinf, 1.0, 1e-3);
    }
  }
}

TEST(HyperbolaOrbit, KeplerResidualAtMachinePrecisionOverAllScales) {
  for (double vinf : {0.0, 1e-3, 1.0, 300.0, 5841.4, 50000.0}) {
    HyperbolaParams p;
    p.v_inf = vinf;
    const HyperbolaOrbit orbit(p);
    const double e = orbit.eccentricity();
    const double k = vinf / std::sqrt(kGM);
    for (double t = 1e-3; t < 2e10; t *= 3.7) {
      const double chi = orbit.universal_anomaly(t);
      double c, s;
      stumpff_hyperbolic(k * chi, c, s);
      const double lhs = e * chi * chi * chi * s + kQ * chi;
      const double rhs = std::sqrt(kGM) * t;
      // Residual relative to the equation's terms: a few ulp.
      EXPECT_NEAR((lhs - rhs) / rhs, 0.0, 1e-14) << "v_inf " << vinf << " t " << t;
      EXPECT_EQ(orbit.universal_anomaly(-t), -chi);
    }
  }
}

TEST(HyperbolaOrbit, StumpffSeriesMatchesClosedFormAtTheSwitch) {
  // Series below x = 2 and closed form above must agree across the switch to ~1e-15.
  for (double x : {1.999999, 2.0, 2.000001}) {
    double c, s;
    stumpff_hyperbolic(x, c, s);
    EXPECT_NEAR(c, (std::cosh(x) - 1.0) / (x * x), 1e-15);
    EXPECT_NEAR(s, (std::sinh(x) - x) / (x * x * x), 1e-15);
  }
  double c0, s0;
  stumpff_hyperbolic(0.0, c0, s0);
  EXPECT_EQ(c0, 0.5);
  EXPECT_EQ(s0, 1.0 / 6.0);
}

TEST(HyperbolaOrbit, BadInputIsRejectedWithAMessage) {
  HyperbolaParams p;
  p.perigee_radius = 0.0;
  try {
    HyperbolaOrbit o(p);
    FAIL() << "accepted q = 0";
  } catch (const EphemerisError& e) {
    EXPECT_EQ(std::string(e.what()),
              "ephemeris.hyperbola: perigee radius must be a finite positive distance (got 0 m)");
  }
  HyperbolaParams pv;
  pv.v_inf = -1.0;
  EXPECT_THROW(HyperbolaOrbit o(pv), EphemerisError);
  HyperbolaParams pg;
  pg.gm = std::nan("");
  EXPECT_THROW(HyperbolaOrbit o(pg), EphemerisError);
  const HyperbolaOrbit orbit;
  EXPECT_THROW(orbit.state(std::nan("")), EphemerisError);
  EXPECT_THROW(orbit.state(INFINITY), EphemerisError);
  // Absurdly far (1e300 s): the state overflows double; a clear error, not inf/NaN.
  try {
    orbit.state(1e300);
    FAIL() << "no error at t = 1e300 s";
  } catch (const EphemerisError& e) {
    EXPECT_EQ(std::string(e.what()),
              "ephemeris.hyperbola: state at t = 1e+300 s overflows (|t| far beyond any encounter window)");
  }
}
