// The resurfaced area against an independent method: the footprints rasterised on a fine
// grid. On the grid the seed's assumptions are applied literally, point by point:
//   - bare underlying surface: a grid point that the initial footprint of a counted grain
//     covered and the final footprint of no counted grain covers (each point once);
//   - fresh grain surface: a grid point in a counted grain's final footprint where the upward
//     facing point of the sphere was, before the grain rolled (without slipping, along the
//     straight path, by phi = min(|d| / R, pi) about the horizontal axis normal to the path),
//     on its lower, unweathered half. Summed over grains, as the seed sums A_sph.
// Random configurations: scattered and crowded grains (overlapping footprints, grains that
// land on others' initial places), coherent slides, moves across the periodic seam.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "components/dem/patch/resurfaced_area.hpp"

using namespace tidesurf;

namespace {

constexpr double kPi = constants::pi;

struct Config {
  std::string kind;
  double L = 2.0;  ///< m, periodic square box
  std::vector<double> r;
  std::vector<Vec3> p0, d;
};

struct Raster {
  double sphere = 0, bare = 0;
  double total() const { return sphere + bare; }
};

/// The raster observer: cells of side L / n, sampled at their centres, periodic in x and y.
/// `cap`: the rolling angle is capped at pi as the analytic code does; false rolls literally.
Raster rasterise(const Config& c, int n, bool cap = true) {
  const double h = c.L / n;
  std::vector<std::uint8_t> under_initial(static_cast<std::size_t>(n) * n, 0), under_final(under_initial);
  Raster out;
  // Calls f(cell index, x - cx, y - cy) for every cell centre strictly inside the disc.
  auto for_disc = [&](double cx, double cy, double R, auto&& f) {
    const long a0 = static_cast<long>(std::floor((cx - R) / h - 0.5)), a1 = static_cast<long>(std::ceil((cx + R) / h));
    const long b0 = static_cast<long>(std::floor((cy - R) / h - 0.5)), b1 = static_cast<long>(std::ceil((cy + R) / h));
    for (long b = b0; b <= b1; ++b)
      for (long a = a0; a <= a1; ++a) {
        const double u = (a + 0.5) * h - cx, v = (b + 0.5) * h - cy;
        if (u * u + v * v >= R * R) continue;
        const long ia = ((a % n) + n) % n, ib = ((b % n) + n) % n;
        f(static_cast<std::size_t>(ib) * n + ia, u, v);
      }
  };
  long fresh_cells = 0;
  for (std::size_t i = 0; i < c.r.size(); ++i) {
    const double R = c.r[i];
    const Vec3 p1 = c.p0[i] + c.d[i];
    for_disc(c.p0[i].x(), c.p0[i].y(), R, [&](std::size_t k, double, double) { under_initial[k] = 1; });
    for_disc(p1.x(), p1.y(), R, [&](std::size_t k, double, double) { under_final[k] = 1; });
    // Rolling: axis z x e (e the unit path direction in the plane), angle phi; the material
    // point now facing up at (u, v) came from n0 = Rot(axis, -phi) n.
    const double dxy = std::hypot(c.d[i].x(), c.d[i].y());
    const Vec3 e(c.d[i].x() / dxy, c.d[i].y() / dxy, 0.0);
    const Vec3 axis(-e.y(), e.x(), 0.0);
    const double phi = cap ? std::min(c.d[i].norm() / R, kPi) : c.d[i].norm() / R;
    const double cs = std::cos(-phi), sn = std::sin(-phi);
    for_disc(p1.x(), p1.y(), R, [&](std::size_t, double u, double v) {
      const Vec3 now(u / R, v / R, std::sqrt(std::max(0.0, 1.0 - (u * u + v * v) / (R * R))));
      const Vec3 before = now * cs + axis.cross(now) * sn + axis * axis.dot(now) * (1.0 - cs);
      fresh_cells += before.z() < 0.0;
    });
  }
  long bare_cells = 0;
  for (std::size_t k = 0; k < under_initial.size(); ++k) bare_cells += under_initial[k] && !under_final[k];
  out.sphere = fresh_cells * h * h;
  out.bare = bare_cells * h * h;
  return out;
}

ResurfacedArea analytic(const Config& c) {
  const std::vector<std::uint8_t> yes(c.r.size(), 1);
  return resurfaced_area(c.r, c.p0, c.d, yes, yes, PatchBox{c.L, c.L, true});
}

double uniform(std::mt19937_64& g, double lo, double hi) {
  return lo + (hi - lo) * std::generate_canonical<double, 53>(g);
}

Vec3 random_move(std::mt19937_64& g, double R, double lo, double hi) {
  const double D = uniform(g, lo, hi) * R, th = uniform(g, 0, 2 * kPi);
  const double dz = uniform(g, -0.3, 0.3) * R;  // a little settling or climbing: 3-D |d| > in-plane
  return Vec3(D * std::cos(th), D * std::sin(th), dz);
}

/// The seed's radii (5.96-17.86 cm), uniform.
double seed_radius(std::mt19937_64& g) { return uniform(g, 0.0596, 0.1786); }

Config random_config(int k) {
  std::mt19937_64 g(1000 + k);
  Config c;
  switch (k % 5) {
    case 0: {  // scattered: few overlaps
      c.kind = "scattered";
      for (int i = 0; i < 15; ++i) {
        c.r.push_back(seed_radius(g));
        c.p0.emplace_back(uniform(g, 0, c.L), uniform(g, 0, c.L), 0.5);
        c.d.push_back(random_move(g, c.r.back(), 0.5, 4.0));
      }
      break;
    }
    case 1: {  // crowded: initial footprints overlap (stacked grains), finals land on initials
      c.kind = "crowded";
      c.L = 1.5;
      for (int i = 0; i < 45; ++i) {
        c.r.push_back(seed_radius(g));
        c.p0.emplace_back(uniform(g, 0, c.L), uniform(g, 0, c.L), 0.5);
        c.d.push_back(random_move(g, c.r.back(), 0.5, 3.0));
      }
      break;
    }
    case 2: {  // a raft on a square lattice sliding as one, across the seam: mostly re-covered
      c.kind = "slide";
      const double R = uniform(g, 0.08, 0.12), th = uniform(g, 0, 2 * kPi), D = uniform(g, 0.6, 2.5) * R;
      const double x0 = uniform(g, 0, c.L), y0 = uniform(g, 0, c.L);
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) {
          c.r.push_back(R * uniform(g, 0.9, 1.0));
          c.p0.emplace_back(x0 + 2.05 * R * a, y0 + 2.05 * R * b, 0.5);
          c.d.emplace_back(D * std::cos(th) + uniform(g, -0.05, 0.05) * R, D * std::sin(th), 0.0);
        }
      break;
    }
    case 3: {  // near the seam, moving across it
      c.kind = "seam";
      for (int i = 0; i < 15; ++i) {
        c.r.push_back(seed_radius(g));
        const double edge = uniform(g, -0.2, 0.2);
        const bool on_x = uniform(g, 0, 1) < 0.5;
        c.p0.emplace_back(on_x ? edge : uniform(g, 0, c.L), on_x ? uniform(g, 0, c.L) : edge, 0.5);
        c.d.push_back(random_move(g, c.r.back(), 0.5, 3.0));
      }
      break;
    }
    default: {  // short moves (0.5-1.5 R), where the linear A_u departs most from the geometry
      c.kind = "short";
      for (int i = 0; i < 25; ++i) {
        c.r.push_back(seed_radius(g));
        c.p0.emplace_back(uniform(g, 0, c.L), uniform(g, 0, c.L), 0.5);
        c.d.push_back(random_move(g, c.r.back(), 0.5, 1.5));
      }
    }
  }
  return c;
}

/// Raster resolution of the checks: 2 mm (1000 cells across 2 m; R / h >= 30), whose error
/// RasterConvergesAsTheCellShrinks measures at a few 1e-4.
int cells(const Config& c) { return static_cast<int>(std::lround(c.L / 2e-3)); }

}  // namespace

// The raster's own error: halving the cell twice (4, 2, 1 mm) the raster closes in on the
// exact union area; at the 2 mm of the checks its error is well below 1 %.
TEST(ResurfacedAreaRaster, RasterConvergesAsTheCellShrinks) {
  for (int k : {0, 1, 2, 4}) {
    const Config c = random_config(k);
    const double exact = analytic(c).total_union_m2;
    ASSERT_GT(exact, 0.0);
    double err[3];
    int i = 0;
    for (double h : {4e-3, 2e-3, 1e-3}) {
      const Raster r = rasterise(c, static_cast<int>(std::lround(c.L / h)));
      err[i++] = std::abs(r.total() - exact) / exact;
    }
    std::printf("%-9s raster - exact, relative: h 4 mm %.2e, 2 mm %.2e, 1 mm %.2e\n", c.kind.c_str(), err[0],
                err[1], err[2]);
    EXPECT_LT(err[1], 1e-3) << c.kind;  // 2 mm, the checks' cell: 10 times below their 1 %
    EXPECT_LT(err[2], std::max(err[0], 1e-4)) << c.kind << ": no convergence";
  }
}

// The analytic code's exact-footprint total (A_sph + union geometry) against the raster on
// 40 random configurations: within 1 % in total and for each part.
TEST(ResurfacedAreaRaster, ExactFootprintsMatchTheRasterOnRandomConfigurations) {
  double worst = 0, seed_lo = INFINITY, seed_hi = 0;
  for (int k = 0; k < 40; ++k) {
    const Config c = random_config(k);
    const ResurfacedArea a = analytic(c);
    const Raster r = rasterise(c, cells(c));
    ASSERT_GT(r.total(), 0.0) << c.kind;
    ASSERT_GT(r.bare, 0.0) << c.kind;  // every configuration bares something
    const double total_err = std::abs(a.total_union_m2 - r.total()) / r.total();
    worst = std::max(worst, total_err);
    EXPECT_LT(total_err, 0.01) << k << " " << c.kind;
    EXPECT_NEAR(a.sphere_m2, r.sphere, 0.01 * r.sphere) << k << " " << c.kind;
    EXPECT_NEAR(a.bare_union_m2, r.bare, 0.01 * r.bare) << k << " " << c.kind;
    // The seed's per-grain formula (the reported percentage) beside the exact geometry.
    const double seed_ratio = a.total_m2 / r.total();
    seed_lo = std::min(seed_lo, seed_ratio);
    seed_hi = std::max(seed_hi, seed_ratio);
    if (k < 5)
      std::printf("%-9s raster %.5f m^2 (sphere %.5f, bare %.5f), exact %.5f, seed formula %.5f (x %.3f)\n",
                  c.kind.c_str(), r.total(), r.sphere, r.bare, a.total_union_m2, a.total_m2, seed_ratio);
  }
  std::printf("40 configurations: worst |exact - raster| / raster %.2e; seed formula / raster %.3f to %.3f\n",
              worst, seed_lo, seed_hi);
}

// Where the seed's formula is exact geometry (disjoint footprints, moves of at least one
// diameter so A_u = pi R^2, no re-covering), it matches the raster within 1 %, with and
// without the rolling-angle cap being reached (|d| > pi R).
TEST(ResurfacedAreaRaster, SeedFormulaMatchesTheRasterWhereItIsExact) {
  std::mt19937_64 g(7);
  for (int k = 0; k < 10; ++k) {
    // 9 grains on a 4/3 m lattice in a 4 m box, rows moving along +x and -x by 2-4.5 R
    // (at most 0.8 m: every final footprint stays 0.53 m from the next grain's initial one).
    Config c;
    c.L = 4.0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const double R = seed_radius(g), D = uniform(g, 2.0, 4.5) * R;
        c.r.push_back(R);
        c.p0.emplace_back(0.2 + 4.0 / 3.0 * a, 0.7 + 4.0 / 3.0 * b, 0.5);
        c.d.emplace_back(b % 2 ? D : -D, 0.0, 0.0);
      }
    const ResurfacedArea a = analytic(c);
    const Raster r = rasterise(c, cells(c));
    EXPECT_NEAR(a.total_m2, r.total(), 0.01 * r.total()) << k;
    EXPECT_EQ(a.recovered_m2, 0.0);
    EXPECT_NEAR(a.total_m2, a.total_union_m2, 1e-12);
  }
}

// The departures, measured on one grain against the raster: (1) the seed's linear A_u is below
// the uncovered area of a disc moved by d < 2R (21 % at small d, 18 % at d = R); (2) the
// rolling-angle cap: rolling literally by phi = d / R > pi turns fresh surface back down, the
// code keeps the whole lower half up.
TEST(ResurfacedAreaRaster, DeparturesFromLiteralGeometryAreTheDocumentedOnes) {
  const double R = 0.15;
  auto one = [&](double D) {
    Config c;
    c.r = {R};
    c.p0 = {Vec3(1.0, 1.0, 0.5)};
    c.d = {Vec3(D * std::cos(0.5), D * std::sin(0.5), 0.0)};  // off the grid's axes: at phi = 3 pi / 2
    // the fresh part is a half disc, whose straight edge along a grid line would cost the
    // cell-centre raster up to half a column of cells
    return c;
  };
  // (1) d = R: exact bare pi R^2 - lens(R, R, R) = 1.9132 R^2; linear pi R^2 / 2 = 1.5708 R^2.
  const Config c1 = one(R);
  const Raster r1 = rasterise(c1, cells(c1));
  const ResurfacedArea a1 = analytic(c1);
  const double exact_bare = kPi * R * R - disc_overlap_area(R, R, R);
  EXPECT_NEAR(r1.bare, exact_bare, 0.002 * exact_bare);
  EXPECT_NEAR(a1.bare_union_m2, exact_bare, 1e-12);
  EXPECT_NEAR(a1.uncovered_m2 / exact_bare, 0.5 * kPi / (kPi - (2 * kPi / 3 - std::sqrt(3.0) / 2)), 1e-12);
  EXPECT_NEAR(a1.uncovered_m2 / r1.bare, 0.821, 0.003);
  // (2) d = 1.5 pi R: literal rolling shows pi/2 R^2 (1 - cos 1.5 pi) = pi/2 R^2 fresh, the
  // capped code pi R^2.
  const Config c2 = one(1.5 * kPi * R);
  const Raster literal = rasterise(c2, cells(c2), false);
  EXPECT_NEAR(literal.sphere, 0.5 * kPi * R * R, 0.002 * kPi * R * R);
  EXPECT_NEAR(analytic(c2).sphere_m2, kPi * R * R, 1e-12);
  EXPECT_NEAR(rasterise(c2, cells(c2), true).sphere, kPi * R * R, 0.002 * kPi * R * R);
}

// The exact union kernel on its own, against hand cases.
TEST(ResurfacedAreaRaster, DiscCoveredByUnionHandCases) {
  const double R = 0.1;
  const Disc a{0, 0, R};
  EXPECT_DOUBLE_EQ(disc_area_covered_by_union(a, {}), 0.0);
  EXPECT_NEAR(disc_area_covered_by_union(a, {Disc{R, 0, R}}), disc_overlap_area(R, R, R), 1e-15);
  // The same disc twice counts once; a disc containing a covers all of it.
  EXPECT_NEAR(disc_area_covered_by_union(a, {Disc{R, 0, R}, Disc{R, 0, R}}), disc_overlap_area(R, R, R), 1e-15);
  EXPECT_NEAR(disc_area_covered_by_union(a, {Disc{0.01, 0, 2 * R}}), kPi * R * R, 1e-15);
  // Two lenses that do not meet add up; a disc inside a counts whole.
  EXPECT_NEAR(disc_area_covered_by_union(a, {Disc{1.5 * R, 0, R}, Disc{-1.5 * R, 0, R}}),
              2 * disc_overlap_area(R, R, 1.5 * R), 1e-15);
  EXPECT_NEAR(disc_area_covered_by_union(a, {Disc{0.02, 0.01, 0.03}}), kPi * 0.03 * 0.03, 1e-15);
}
