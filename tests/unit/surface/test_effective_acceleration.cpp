// Effective surface acceleration and slope kernels (components/surface/effective_acceleration.hpp,
// slope_statistics.hpp) against closed forms on a spinning sphere.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "components/surface/effective_acceleration.hpp"
#include "components/surface/slope_statistics.hpp"
#include "framework/angles.hpp"

using namespace tidesurf;

namespace {
constexpr double kPi = constants::pi;
Vec3 on_sphere(double a, double lat, double lon) {
  return a * Vec3(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
}
}  // namespace

TEST(EffectiveAcceleration, CentrifugalPointsAwayFromSpinAxisAtEquator) {
  const double W = 2 * kPi / (30.6 * 3600);
  const Vec3 w(0, 0, W);
  for (double lon : {0.0, 1.0, 2.5, -2.0}) {
    const Vec3 r = on_sphere(170.0, 0.0, lon);
    const Vec3 a = rotational_acceleration(w, Vec3::Zero(), r);
    EXPECT_NEAR(a.dot(r.normalized()), W * W * 170.0, 1e-15 * W * W * 170.0);  // outward, w^2 r
    EXPECT_LT((a - W * W * r).norm(), 1e-15 * W * W * 170.0);
  }
  // On the axis: nothing.
  EXPECT_LT(rotational_acceleration(w, Vec3::Zero(), Vec3(0, 0, 100.0)).norm(), 1e-25);
  // Euler term: -w_dot x r; w_dot along z at a point on +x gives -y (lags the spin-up).
  const Vec3 e = rotational_acceleration(Vec3::Zero(), Vec3(0, 0, 1e-9), Vec3(100.0, 0, 0));
  EXPECT_NEAR(e.y(), -1e-7, 1e-20);
}

TEST(EffectiveAcceleration, SpinningSphereSlopeClosedForm) {
  // Uniform sphere of radius a: surface gravity g radial inward. Spin W about z. At latitude
  // phi the net acceleration has inward component g - W^2 a cos^2(phi) and a tangential
  // (equatorward) component W^2 a cos(phi) sin(phi), so
  //   tan(theta) = W^2 a cos(phi) sin(phi) / (g - W^2 a cos^2(phi)).
  const double a = 200.0, rho = 2000.0;
  const double gm = constants::G * 4.0 / 3.0 * kPi * a * a * a * rho;
  const double g = gm / (a * a);
  const double W = std::sqrt(0.3 * g / a);  // centrifugal 30 % of gravity at the equator
  for (double lat_deg : {-75.0, -30.0, 0.0, 10.0, 45.0, 60.0, 89.0}) {
    for (double lon : {0.0, 2.0}) {
      const double phi = deg_to_rad(lat_deg);
      const Vec3 r = on_sphere(a, phi, lon);
      const Vec3 n = r.normalized();
      const Vec3 a_net = effective_acceleration(-g * n, Vec3::Zero(), Vec3(0, 0, W), Vec3::Zero(), r);
      const FacetSlope s = facet_slope(n, a_net);
      const double c = W * W * a * std::cos(phi);
      const double expect = std::atan2(c * std::abs(std::sin(phi)), g - c * std::cos(phi));
      EXPECT_NEAR(s.slope, expect, 1e-12) << "lat " << lat_deg;
      EXPECT_FALSE(s.lofting);
    }
  }
  // Spin past break-up: the equator lofts (n . a_net > 0), the pole does not.
  const double Wfast = std::sqrt(1.5 * g / a);
  const Vec3 re = on_sphere(a, 0, 0), rp = on_sphere(a, kPi / 2, 0);
  const FacetSlope se = facet_slope(re.normalized(),
      effective_acceleration(-g * re.normalized(), Vec3::Zero(), Vec3(0, 0, Wfast), Vec3::Zero(), re));
  EXPECT_TRUE(se.lofting);
  EXPECT_GT(se.slope, kPi / 2);
  const FacetSlope sp = facet_slope(rp.normalized(),
      effective_acceleration(-g * rp.normalized(), Vec3::Zero(), Vec3(0, 0, Wfast), Vec3::Zero(), rp));
  EXPECT_FALSE(sp.lofting);
  EXPECT_NEAR(sp.slope, 0.0, 1e-15);
  // Zero net acceleration has no direction: lofting, slope NaN.
  EXPECT_TRUE(facet_slope(Vec3::UnitZ(), Vec3::Zero()).lofting);
}

TEST(EffectiveAcceleration, BatchMatchesScalar) {
  std::vector<Vec3> r{{100, 0, 0}, {0, 120, 30}}, n{Vec3(1, 0, 0), Vec3(0, 1, 0.2).normalized()};
  std::vector<Vec3> ag{{-1e-4, 0, 0}, {0, -1e-4, 0}}, at{{1e-6, 0, 0}, {0, -5e-7, 0}}, anet(2);
  std::vector<FacetSlope> sl(2);
  const Vec3 w(1e-5, 2e-5, 5e-5), wd(1e-10, 0, -2e-10);
  effective_acceleration_field(2, r.data(), n.data(), ag.data(), at.data(), w, wd, anet.data(), sl.data());
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(anet[i], effective_acceleration(ag[i], at[i], w, wd, r[i]));
    EXPECT_EQ(sl[i].slope, facet_slope(n[i], anet[i]).slope);
  }
}

TEST(SlopeStatistics, AccumulatesSignedMaxChangeAndLofting) {
  SlopeStatistics st(3);
  // facet 0: 10, 11, 8.5, 9 deg -> max change -1.5 at t=2; facet 1: lofts at t=1 only;
  // facet 2: lofting at the start, then 20, 21 -> reference is the t=1 sample.
  const double d = deg_to_rad(1.0);  // radians per degree
  st.add(0.0, {{10 * d, false}, {5 * d, false}, {100 * d, true}});
  st.add(1.0, {{11 * d, false}, {95 * d, true}, {20 * d, false}});
  st.add(2.0, {{8.5 * d, false}, {5.5 * d, false}, {21 * d, false}});
  st.add(3.0, {{9 * d, false}, {5.2 * d, false}, {20.5 * d, false}});
  const auto& f0 = st[0];
  EXPECT_NEAR(f0.initial_slope, 10 * d, 1e-15);
  EXPECT_NEAR(f0.max_change, -1.5 * d, 1e-15);
  EXPECT_EQ(f0.t_max_change, 2.0);
  EXPECT_NEAR(f0.variation, -1.0 * d, 1e-15);
  EXPECT_NEAR(f0.min_slope, 8.5 * d, 1e-15);
  EXPECT_NEAR(f0.max_slope, 11 * d, 1e-15);
  EXPECT_FALSE(f0.lofting_ever);
  EXPECT_TRUE(st[1].lofting_ever);
  EXPECT_EQ(st[1].lofting_samples, 1u);
  EXPECT_NEAR(st[1].max_slope, 5.5 * d, 1e-15);
  EXPECT_EQ(st[2].t_initial, 1.0);
  EXPECT_NEAR(st[2].initial_slope, 20 * d, 1e-15);
  EXPECT_NEAR(st[2].max_change, 1.0 * d, 1e-15);
  EXPECT_EQ(st.samples(), 4u);
  // Wrong size and non-increasing time are refused with a message.
  EXPECT_THROW(st.add(4.0, {{0.1, false}}), std::invalid_argument);
  try {
    st.add(3.0, {{0.1, false}, {0.1, false}, {0.1, false}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not after the previous sample"), std::string::npos);
  }
}
