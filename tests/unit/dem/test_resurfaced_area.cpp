// Resurfaced area of a patch: the per-grain formulas, the lens overlap, and hand-built
// geometries (one rolled sphere, re-covering, top layer, threshold, periodic images).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "components/dem/patch/resurfaced_area.hpp"
#include "framework/errors.hpp"

using namespace tidesurf;

namespace {

constexpr double kPi = constants::pi;
const std::vector<std::uint8_t> kOne{1};

/// Closed-form results are evaluated in double with a handful of operations: agreement to a
/// few ulps of the total, 1e-12 relative, is what they can be held to.
constexpr double kRel = 1e-12;

/// Area of the lens of two discs by independent quadrature: integrate the chord length of the
/// intersection along x (midpoint rule, n strips). Error ~ n^-1.5 near the tangent ends.
double lens_by_quadrature(double r1, double r2, double s, int n) {
  const double lo = std::max(-r1, s - r2), hi = std::min(r1, s + r2);
  if (hi <= lo) return 0.0;
  const double h = (hi - lo) / n;
  double a = 0.0;
  for (int k = 0; k < n; ++k) {
    const double x = lo + (k + 0.5) * h;
    const double y1 = std::sqrt(std::max(0.0, r1 * r1 - x * x));
    const double y2 = std::sqrt(std::max(0.0, r2 * r2 - (x - s) * (x - s)));
    a += 2.0 * std::min(y1, y2) * h;
  }
  return a;
}

ResurfacedArea one_sphere(double R, const Vec3& d, const PatchBox& box = {}) {
  return resurfaced_area({R}, {Vec3(4, 4, 0.5)}, {d}, kOne, kOne, box);
}

}  // namespace

TEST(ResurfacedArea, LensAreaMatchesClosedFormAndQuadrature) {
  const double R = 0.1;
  // Equal discs one radius apart: 2 R^2 acos(1/2) - (R/2) sqrt(3) R = (2 pi/3 - sqrt 3/2) R^2.
  EXPECT_NEAR(disc_overlap_area(R, R, R), (2 * kPi / 3 - std::sqrt(3.0) / 2) * R * R, kRel * R * R);
  EXPECT_DOUBLE_EQ(disc_overlap_area(R, R, 0.0), kPi * R * R);
  EXPECT_DOUBLE_EQ(disc_overlap_area(R, R, 2 * R), 0.0);  // tangent
  EXPECT_DOUBLE_EQ(disc_overlap_area(0.2, 0.05, 0.1), kPi * 0.05 * 0.05);  // contained
  // Unequal radii, partial overlaps: 2e5 strips give ~1e-7 relative (checked by halving n).
  for (double s : {0.06, 0.12, 0.2, 0.24}) {
    const double q = lens_by_quadrature(0.15, 0.1, s, 200000);
    EXPECT_NEAR(disc_overlap_area(0.15, 0.1, s), q, 1e-6 * q) << "s = " << s;
  }
}

TEST(ResurfacedArea, RevealedSphereAreaIsTheMapViewOfTheExposedLune) {
  // Independent check of A_sph = pi/2 R^2 (1 - cos phi): a sphere rolled by phi about +y shows
  // from above, at disc point (x, y), the surface point u = (x, y, sqrt(1 - r^2)) that was at
  // R_y(-phi) u before; it is fresh where that old point faced down (old z < 0). The fresh
  // map-view area, by a midpoint grid of 1000 x 1000 cells over the unit disc, must be the
  // formula; grid error ~ boundary length x cell / area ~ 2e-3 bounds it.
  for (double phi : {0.5, 1.0, 2.0, kPi}) {
    const int n = 1000;
    const double h = 2.0 / n;
    double fresh = 0.0;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        const double x = -1 + (a + 0.5) * h, y = -1 + (b + 0.5) * h, r2 = x * x + y * y;
        if (r2 >= 1) continue;
        const double z_old = std::sin(phi) * x + std::cos(phi) * std::sqrt(1 - r2);
        if (z_old < 0) fresh += h * h;
      }
    EXPECT_NEAR(fresh, revealed_sphere_area(1.0, phi), 2e-3 * kPi) << "phi = " << phi;
  }
}

TEST(ResurfacedArea, OneSphereRolledOneDiameter) {
  // d = 2R: phi = 2 rad, A_sph = pi/2 R^2 (1 - cos 2) = 0.70807 pi R^2; the footprint has
  // just cleared its old place, A_u = pi R^2. Total 1.70807 pi R^2 (not quite two cross
  // sections: the grain has turned 114.6 deg, not 180).
  const double R = 0.1;
  const auto r = one_sphere(R, Vec3(2 * R, 0, 0));
  EXPECT_NEAR(r.sphere_m2, 0.5 * kPi * R * R * (1 - std::cos(2.0)), kRel * R * R);
  EXPECT_NEAR(r.uncovered_m2, kPi * R * R, kRel * R * R);
  EXPECT_NEAR(r.total_m2, kPi * R * R * 1.7080734182735712, kRel * R * R);
  EXPECT_EQ(r.recovered_m2, 0.0);
  EXPECT_EQ(r.n_counted, 1u);
  EXPECT_NEAR(r.percent, 100 * r.total_m2 / 64.0, kRel);
  EXPECT_EQ(r.patch_area_m2, 64.0);
}

TEST(ResurfacedArea, OneSphereRolledHalfItsCircumferenceCountsTwiceItsCrossSection) {
  // The "twice its cross section" holds where the grain is turned over completely:
  // rolled without slipping by half its circumference, d = pi R, phi = pi: A_sph = pi R^2
  // (the whole formerly hidden half now faces up) and A_u = pi R^2 (d > 2R). Any farther
  // roll keeps 2 pi R^2 (phi is capped at pi; A_u at the full footprint).
  const double R = 0.15;
  for (double d : {kPi * R, 4 * R, 10 * R}) {
    const auto r = one_sphere(R, Vec3(0, d, 0));
    EXPECT_NEAR(r.total_m2, 2 * kPi * R * R, kRel * R * R) << "d = " << d;
  }
  // Below one diameter A_u is linear in d: at d = R, A_u = pi R^2 / 2.
  EXPECT_NEAR(uncovered_area(R, R), 0.5 * kPi * R * R, kRel * R * R);
  // At d >= 2R the contract's linear A_u equals the exact uncovered area pi R^2 - lens(d).
  EXPECT_NEAR(uncovered_area(R, 2 * R), kPi * R * R - disc_overlap_area(R, R, 2 * R), kRel * R * R);
}

TEST(ResurfacedArea, FinalFootprintOfAnotherGrainReCoversTheUncoveredSurface) {
  // A at (1, 1) rolls 4R along +x (its own footprints are disjoint, A_u = pi R^2); B starts at
  // (2, 1) and ends at (1.1, 1), one radius from A's initial centre, so B's final footprint
  // re-covers the lens (2 pi/3 - sqrt 3/2) R^2 of A's uncovered surface. B's initial
  // footprint is 0.6 m from A's final one: nothing else overlaps. Both have phi capped at pi.
  const double R = 0.1;
  const std::vector<double> radius{R, R};
  const std::vector<Vec3> p0{Vec3(1, 1, 0.5), Vec3(2, 1, 0.5)};
  const std::vector<Vec3> d{Vec3(4 * R, 0, 0), Vec3(-0.9, 0, 0)};
  const std::vector<std::uint8_t> yes{1, 1};
  const auto r = resurfaced_area(radius, p0, d, yes, yes, PatchBox{});
  const double lens = (2 * kPi / 3 - std::sqrt(3.0) / 2) * R * R;
  EXPECT_NEAR(r.recovered_m2, lens, kRel * R * R);
  EXPECT_NEAR(r.total_m2, 4 * kPi * R * R - lens, kRel * R * R);
  EXPECT_NEAR(r.per_particle_m2[0], 2 * kPi * R * R - lens, kRel * R * R);
  EXPECT_NEAR(r.per_particle_m2[1], 2 * kPi * R * R, kRel * R * R);
  // If B did not move significantly its footprint is not a "moved final footprint": no lens.
  const auto still = resurfaced_area(radius, p0, d, yes, {1, 0}, PatchBox{});
  EXPECT_EQ(still.recovered_m2, 0.0);
}

TEST(ResurfacedArea, ReCoveringIsCappedAtTheUncoveredArea) {
  // Three grains end exactly on A's initial footprint (stacked in map view): the sum of
  // their lenses, 3 pi R^2, must not subtract more than A's uncovered area pi R^2 (no
  // double subtraction of the same surface).
  const double R = 0.1;
  const std::vector<double> radius(4, R);
  const std::vector<Vec3> p0{Vec3(1, 1, 0.5), Vec3(3, 1, 0.5), Vec3(3, 2, 0.5), Vec3(3, 3, 0.5)};
  std::vector<Vec3> d{Vec3(0, 1, 0)};
  for (int k = 1; k < 4; ++k) d.push_back(p0[0] - p0[k]);
  const std::vector<std::uint8_t> yes(4, 1);
  const auto r = resurfaced_area(radius, p0, d, yes, yes, PatchBox{});
  EXPECT_NEAR(r.per_particle_m2[0], kPi * R * R, kRel * R * R);  // only A_sph (phi capped) left
  EXPECT_NEAR(r.recovered_m2, kPi * R * R, kRel * R * R);
}

TEST(ResurfacedArea, GrainBelowTheTopLayerCountsNothing) {
  // A bed column: four surface grains with tops at 1.1 m, R_max = 0.1 m, so the top layer is
  // z >= 1.1 - 3 * 0.1 = 0.8 m. The grain at z = 0.1 m is buried; the one at 0.85 m is not.
  const std::vector<double> radius(6, 0.1);
  const std::vector<Vec3> p0{Vec3(0.2, 0.2, 1.0), Vec3(0.6, 0.2, 1.0), Vec3(0.2, 0.6, 1.0),
                             Vec3(0.6, 0.6, 1.0), Vec3(0.4, 0.4, 0.1), Vec3(0.4, 0.3, 0.85)};
  const PatchBox box{2.0, 2.0, true};
  TopLayerOptions opt;
  opt.column_size = 1.0;  // the whole group in one column
  const auto top = top_layer_flags(radius, p0, box, opt);
  EXPECT_EQ(top, (std::vector<std::uint8_t>{1, 1, 1, 1, 0, 1}));
  // A nominal R_max of 0.4 m makes the layer 1.2 m deep: every grain is in it.
  opt.r_max = 0.4;
  EXPECT_EQ(top_layer_flags(radius, p0, box, opt), (std::vector<std::uint8_t>(6, 1)));
  opt.r_max = 0.0;
  std::vector<Vec3> d(6, Vec3::Zero());
  d[4] = Vec3(0.5, 0, 0);  // only the buried grain moves
  const auto r = resurfaced_area(radius, p0, d, top, moved_flags(radius, d), box);
  EXPECT_EQ(r.n_moved, 1u);
  EXPECT_EQ(r.n_counted, 0u);
  EXPECT_EQ(r.total_m2, 0.0);
}

TEST(ResurfacedArea, TopLayerFollowsTheLocalSurfaceHeight) {
  // A step: column x < 1 has its surface at 2.1 m, column x > 1 at 1.1 m (1 m columns).
  // Per column, the grain at z = 0.9 m is 0.2 m under its own surface: top. With one global
  // surface (2.1 m) it is 1.2 m deep: not top.
  const std::vector<double> radius(3, 0.1);
  const std::vector<Vec3> p0{Vec3(0.5, 0.5, 2.0), Vec3(1.5, 0.5, 1.0), Vec3(1.5, 0.7, 0.9)};
  const PatchBox box{2.0, 1.0, true};
  TopLayerOptions col;
  col.column_size = 1.0;
  EXPECT_EQ(top_layer_flags(radius, p0, box, col), (std::vector<std::uint8_t>{1, 1, 1}));
  TopLayerOptions global;
  global.per_column = false;
  EXPECT_EQ(top_layer_flags(radius, p0, box, global), (std::vector<std::uint8_t>{1, 0, 0}));
}

TEST(ResurfacedArea, GrainBelowTheThresholdCountsNothing) {
  const double R = 0.1;
  const std::vector<double> radius{R};
  // |d| = 0.5 R is not "more than half a radius"; 0.51 R is.
  const std::vector<Vec3> at{Vec3(0.5 * R, 0, 0)}, past{Vec3(0, 0.51 * R, 0)};
  EXPECT_EQ(moved_flags(radius, at, 0.5), std::vector<std::uint8_t>{0});
  EXPECT_EQ(moved_flags(radius, past, 0.5), std::vector<std::uint8_t>{1});
  EXPECT_EQ(moved_flags(radius, past, 1.0), std::vector<std::uint8_t>{0});  // the caption's 1 R
  const auto r = resurfaced_area(radius, {Vec3(1, 1, 1)}, at, kOne, moved_flags(radius, at),
                                 PatchBox{});
  EXPECT_EQ(r.total_m2, 0.0);
  EXPECT_EQ(r.n_counted, 0u);
}

TEST(ResurfacedArea, PeriodicImagesReCoverAcrossTheSeam) {
  // A starts at x = 0.05 by the left side; B ends at x = 7.97, 0.08 m from A's initial centre
  // through the periodic seam (8 m box). Without periodicity they are 7.92 m apart.
  const double R = 0.1;
  const std::vector<double> radius{R, R};
  const std::vector<Vec3> p0{Vec3(0.05, 4, 0.5), Vec3(7.0, 4, 0.5)};
  const std::vector<Vec3> d{Vec3(0.5, 0, 0), Vec3(0.97, 0, 0)};
  const std::vector<std::uint8_t> yes{1, 1};
  const auto periodic = resurfaced_area(radius, p0, d, yes, yes, PatchBox{8, 8, true});
  const auto open = resurfaced_area(radius, p0, d, yes, yes, PatchBox{8, 8, false});
  EXPECT_NEAR(periodic.recovered_m2, disc_overlap_area(R, R, 0.08), kRel * R * R);
  EXPECT_EQ(open.recovered_m2, 0.0);
  // A whole-patch shift changes nothing in a periodic box (wrapped initial positions too).
  std::vector<Vec3> shifted = p0;
  for (auto& p : shifted) {
    p += Vec3(3.3, -2.1, 0);
    p.x() -= 8 * std::floor(p.x() / 8);
    p.y() -= 8 * std::floor(p.y() / 8);
  }
  const auto moved = resurfaced_area(radius, shifted, d, yes, yes, PatchBox{8, 8, true});
  EXPECT_NEAR(moved.total_m2, periodic.total_m2, kRel * R * R);
}

TEST(ResurfacedArea, WrappedPositionsGiveMinimumImageDisplacements) {
  const PatchBox box{8, 8, true};
  const auto d = displacements({Vec3(7.9, 0.1, 1)}, {Vec3(0.2, 7.8, 1.1)}, box, true);
  EXPECT_NEAR(d[0].x(), 0.3, 1e-12);
  EXPECT_NEAR(d[0].y(), -0.3, 1e-12);
  EXPECT_NEAR(d[0].z(), 0.1, 1e-12);
  const auto raw = displacements({Vec3(7.9, 0.1, 1)}, {Vec3(0.2, 7.8, 1.1)}, box, false);
  EXPECT_NEAR(raw[0].x(), -7.7, 1e-12);
}

TEST(ResurfacedArea, TimeSeriesStartsAtZeroAndFollowsTheMotion) {
  const double R = 0.1;
  const std::vector<double> radius{R};
  const Vec3 p(4, 4, 0.5);
  // Frames: start, 0.3 R (below threshold), 1 R, 2 R, back home.
  const std::vector<std::vector<Vec3>> frames{{p}, {p + Vec3(0.3 * R, 0, 0)}, {p + Vec3(R, 0, 0)},
                                              {p + Vec3(2 * R, 0, 0)}, {p}};
  const auto s = resurfaced_area_series(radius, frames, kOne, PatchBox{});
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(s[0].total_m2, 0.0);
  EXPECT_EQ(s[1].total_m2, 0.0);
  EXPECT_NEAR(s[2].total_m2,
              0.5 * kPi * R * R * (1 - std::cos(1.0)) + 0.5 * kPi * R * R, kRel * R * R);
  EXPECT_NEAR(s[3].total_m2, kPi * R * R * 1.7080734182735712, kRel * R * R);
  EXPECT_EQ(s[4].total_m2, 0.0);  // net displacement zero: nothing counts
}

TEST(ResurfacedArea, BadInputIsRejectedWithAClearMessage) {
  const std::vector<double> radius{0.1, 0.1};
  const std::vector<Vec3> p{Vec3::Zero(), Vec3::Ones()};
  const std::vector<std::uint8_t> yes{1, 1};
  try {
    resurfaced_area(radius, p, {Vec3::Zero()}, yes, yes, PatchBox{});
    FAIL() << "no throw";
  } catch (const RunError& e) {
    EXPECT_STREQ(e.what(),
                 "resurfaced_area: displacement has 1 entries, expected one per particle (2)");
  }
  EXPECT_THROW(resurfaced_area({0.1, -0.1}, p, p, yes, yes, PatchBox{}), RunError);
  EXPECT_THROW(resurfaced_area(radius, {Vec3::Zero(), Vec3(NAN, 0, 0)}, p, yes, yes, PatchBox{}),
               RunError);
  // 4 R_max > L: the minimum image could miss a second overlapping image.
  EXPECT_THROW(resurfaced_area({0.3, 0.3}, p, p, yes, yes, PatchBox{1.0, 1.0, true}), RunError);
  EXPECT_THROW(moved_flags(radius, p, -1.0), RunError);
  EXPECT_THROW(top_layer_flags(radius, p, PatchBox{0.0, 1.0, true}), RunError);
}

TEST(ResurfacedArea, ManyGrainsMatchTheBruteForcePairSum) {
  // The bucket grid must find exactly the pairs a brute-force double loop finds: 400 grains
  // on a jittered lattice in a 4 x 4 m periodic box, each moved by up to 0.3 m.
  const std::size_t n = 400;
  std::vector<double> radius(n);
  std::vector<Vec3> p0(n), d(n);
  std::uint64_t s = 12345;
  auto u = [&] {  // tiny LCG: deterministic, independent of the library
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) / 9007199254740992.0;
  };
  for (std::size_t i = 0; i < n; ++i) {
    radius[i] = 0.06 + 0.1 * u();
    p0[i] = Vec3(0.2 * (i % 20) + 0.05 * u(), 0.2 * (i / 20) + 0.05 * u(), 0.5);
    d[i] = Vec3(0.6 * u() - 0.3, 0.6 * u() - 0.3, 0.0);
  }
  const PatchBox box{4, 4, true};
  const std::vector<std::uint8_t> yes(n, 1);
  const auto r = resurfaced_area(radius, p0, d, yes, yes, box);
  double expected = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double lens = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      Vec3 sep = p0[i] - (p0[j] + d[j]);
      sep.x() -= 4 * std::round(sep.x() / 4);
      sep.y() -= 4 * std::round(sep.y() / 4);
      lens += disc_overlap_area(radius[i], radius[j], std::hypot(sep.x(), sep.y()));
    }
    const double dist = d[i].norm();
    expected += revealed_sphere_area(radius[i], dist) + uncovered_area(radius[i], dist) -
                std::min(uncovered_area(radius[i], dist), lens);
  }
  EXPECT_GT(r.recovered_m2, 0.0);
  EXPECT_NEAR(r.total_m2, expected, 1e-12 * expected);
}
