// Tide kernels (components/surface/tide.hpp) against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "components/surface/tide.hpp"

using namespace tidesurf;

namespace {
constexpr double kGM = constants::GM_earth;
constexpr double kQ = 38011.5e3;

// Naive exact tide in long double (64-bit mantissa): an independent reference for points where
// the cancellation (~|r|/|R|) leaves it enough digits.
Vec3 tide_naive_ld(const Vec3& R, const Vec3& r, double gm) {
  long double d[3], Rl[3], d2 = 0, R2 = 0;
  for (int i = 0; i < 3; ++i) {
    Rl[i] = R[i];
    d[i] = (long double)R[i] - (long double)r[i];
    d2 += d[i] * d[i];
    R2 += Rl[i] * Rl[i];
  }
  const long double d3 = d2 * std::sqrt(d2), R3 = R2 * std::sqrt(R2);
  Vec3 a;
  for (int i = 0; i < 3; ++i) a[i] = double(gm * (d[i] / d3 - Rl[i] / R3));
  return a;
}
}  // namespace

TEST(Tide, PerigeeEarthLineValue) {
  // Point 170 m from the centre toward Earth, Earth at perigee distance q: the tide is
  // 2 GM r/q^3 = 2.47e-6 m/s^2 up to a relative (3/2) r/q = 7e-6 correction.
  const Vec3 R(kQ, 0, 0), r(170.0, 0, 0);
  const Vec3 a = tide_exact(R, r, kGM);
  const double expected = 2 * kGM * 170.0 / (kQ * kQ * kQ);
  EXPECT_NEAR(expected, 2.47e-6, 0.005e-6);
  EXPECT_NEAR(a.x() / expected, 1.0, 1e-3);
  EXPECT_GT(a.x(), 0.0);  // toward Earth on the near side
  EXPECT_NEAR(a.y(), 0.0, 1e-20);
  // Far side: also stretched, away from Earth.
  EXPECT_LT(tide_exact(R, -r, kGM).x(), 0.0);
  // Perpendicular: compressed toward the centre with half the magnitude.
  const Vec3 ap = tide_exact(R, Vec3(0, 170.0, 0), kGM);
  EXPECT_NEAR(ap.y() / (-0.5 * expected), 1.0, 1e-3);
}

TEST(Tide, OnAxisClosedFormAtTinyRatio) {
  // On the Earth line at r = eps R the exact tide is GM/R^2 [(1-eps)^-2 - 1]
  // = GM/R^2 eps (2 - eps)/(1 - eps)^2 (cancellation-free identity). The stable formula must
  // match to near machine precision; the naive double form would lose ~6 digits at 1e-6.
  for (double eps : {1e-3, 1e-6, 1e-9}) {
    const double Rn = kQ;
    const Vec3 R = Vec3(1, 2, -2).normalized() * Rn;
    const Vec3 r = R * eps;
    const double expect = kGM / (Rn * Rn) * eps * (2 - eps) / ((1 - eps) * (1 - eps));
    const Vec3 a = tide_exact(R, r, kGM);
    EXPECT_NEAR(a.dot(R.normalized()) / expect, 1.0, 1e-13) << "eps=" << eps;
    EXPECT_LT((a - a.dot(R.normalized()) * R.normalized()).norm(), 1e-13 * expect);
  }
}

TEST(Tide, GenericPointMatchesLongDouble) {
  // long double keeps ~19 digits; the cancellation costs log10(1/eps), so at eps = 1e-3 the
  // reference is good to ~1e-15 and at 1e-6 to ~1e-12 (relative to |a|).
  const Vec3 R = Vec3(0.3, -0.8, 0.5).normalized() * kQ;
  for (double eps : {1e-3, 1e-6}) {
    const Vec3 r = Vec3(0.7, 0.2, -0.4).normalized() * (eps * kQ);
    const Vec3 a = tide_exact(R, r, kGM), ref = tide_naive_ld(R, r, kGM);
    EXPECT_LT((a - ref).norm() / ref.norm(), eps < 1e-4 ? 1e-11 : 1e-13) << "eps=" << eps;
  }
}

TEST(Tide, QuadrupoleConvergesAtFirstOrder) {
  // Exact = quadrupole (O(eps)) + octupole (O(eps^2)) + ..., so the relative error of the
  // quadrupole form is O(eps^1): measure the log-log slope between eps = 1e-2 and 1e-4.
  const Vec3 R = Vec3(0.3, -0.8, 0.5).normalized() * kQ;
  const Vec3 dir = Vec3(0.7, 0.2, -0.4).normalized();
  std::vector<double> eps{1e-2, 1e-3, 1e-4}, err;
  for (double e : eps) {
    const Vec3 r = dir * (e * kQ);
    const Vec3 ex = tide_exact(R, r, kGM);
    err.push_back((tide_quadrupole(R, r, kGM) - ex).norm() / ex.norm());
  }
  for (std::size_t i = 0; i + 1 < eps.size(); ++i) {
    const double order = std::log(err[i] / err[i + 1]) / std::log(eps[i] / eps[i + 1]);
    EXPECT_NEAR(order, 1.0, 0.02) << "between eps " << eps[i] << " and " << eps[i + 1];
  }
  // And its size at Apophis scale (r = 170 m at perigee): eps = 4.5e-6 relative.
  const Vec3 r = dir * 170.0;
  const Vec3 ex = tide_exact(R, r, kGM);
  EXPECT_LT((tide_quadrupole(R, r, kGM) - ex).norm() / ex.norm(), 1e-5);
}
