// Patch self-gravity kernels (components/dem/engine/self_gravity.hpp): the slab formula by hand,
// Newton's law for a pair, the far-field and tape terms against closed forms, direct against
// slab on a wide layer, momentum conservation, thread independence and bad input.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "components/dem/engine/self_gravity.hpp"
#include "framework/math.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

namespace {

constexpr double kG = 6.67430e-11;

struct Field {
  std::vector<double> x, y, z;
};

Field run(const Particles& p, double Lx, double Ly, const SelfGravityOptions& o, int threads = 1) {
  Field f;
  self_gravity_acceleration(p, Lx, Ly, o, f.x, f.y, f.z, threads);
  return f;
}

SelfGravityOptions mode(SelfGravityMode m) {
  SelfGravityOptions o;
  o.mode = m;
  return o;
}

void add(Particles& p, double x, double y, double z, double r, double m) {
  const std::size_t k = p.size();
  Particles q;
  q.resize(k + 1);
  for (std::size_t i = 0; i < k; ++i) {
    q.x[i] = p.x[i]; q.y[i] = p.y[i]; q.z[i] = p.z[i];
    q.radius[i] = p.radius[i]; q.mass[i] = p.mass[i]; q.lofted[i] = p.lofted[i];
  }
  q.x[k] = x; q.y[k] = y; q.z[k] = z; q.radius[k] = r; q.mass[k] = m;
  p = q;
}

/// n particles uniform in [0, L)^2 x [z0, z1], radius r, masses in [m0, m1].
Particles random_layer(std::size_t n, double L, double z0, double z1, double r, double m0,
                       double m1, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0, L), uz(z0, z1), um(m0, m1);
  Particles p;
  p.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    p.x[k] = ux(rng);
    p.y[k] = ux(rng);
    p.z[k] = uz(rng);
    p.radius[k] = r;
    p.mass[k] = um(rng);
  }
  return p;
}

}  // namespace

TEST(SelfGravity, NoneIsZero) {
  const Particles p = random_layer(50, 2.0, 0.1, 0.5, 0.05, 1, 2, 1);
  const Field f = run(p, 2.0, 2.0, SelfGravityOptions{});
  ASSERT_EQ(f.z.size(), p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_EQ(f.x[k], 0.0);
    EXPECT_EQ(f.y[k], 0.0);
    EXPECT_EQ(f.z[k], 0.0);
  }
}

// A 4 x 4 x 5 lattice of equal spheres, inserted in a scrambled order, plus a heavy lofted
// particle high above. Layer k (0 = bottom) has 4 layers above it and shares its height with
// 15 others: g = 2 pi G (2 (4 - k) + 1) sigma_layer. Only sums of a few equal terms: 1e-12.
TEST(SelfGravity, SlabLatticeByHand) {
  const int nx = 4, nz = 5, n = nx * nx * nz;
  const double d = 0.2, L = nx * d, m = 2.5;
  Particles p;
  p.resize(n);
  for (int q = 0; q < n; ++q) {
    const int k = (q * 37) % n;  // 37 is coprime to 80: a permutation of the sites
    p.x[q] = (k % nx + 0.5) * d;
    p.y[q] = ((k / nx) % nx + 0.5) * d;
    p.z[q] = 0.1 + (k / (nx * nx)) * d;
    p.radius[q] = 0.1;
    p.mass[q] = m;
  }
  add(p, 0.3, 0.3, 5.0, 0.1, 1e6);
  p.lofted[n] = 1;
  const Field f = run(p, L, L, mode(SelfGravityMode::slab));
  const double sigma_layer = nx * nx * m / (L * L);
  const double top = 2 * constants::pi * kG * sigma_layer;            // k = 4
  const double bottom = 2 * constants::pi * kG * 9 * sigma_layer;     // k = 0
  for (int q = 0; q < n; ++q) {
    const int layer = static_cast<int>(std::lround((p.z[q] - 0.1) / d));
    const double expect = 2 * constants::pi * kG * (2 * (nz - 1 - layer) + 1) * sigma_layer;
    EXPECT_NEAR(f.z[q], expect, 1e-12 * expect) << "particle " << q << " layer " << layer;
    EXPECT_EQ(f.x[q], 0.0);
    EXPECT_EQ(f.y[q], 0.0);
    if (layer == nz - 1) {
      EXPECT_NEAR(f.z[q], top, 1e-12 * top);
    }
    if (layer == 0) {
      EXPECT_NEAR(f.z[q], bottom, 1e-12 * bottom);
    }
  }
  EXPECT_EQ(f.z[n], 0.0);  // lofted: gets nothing (and its 1e6 kg pulled nobody above)
}

// Distinct heights: g_i = 4 pi G sigma_above + 2 pi G m_i / A. Top ~0, bottom ~4 pi G sigma.
TEST(SelfGravity, SlabColumnByHand) {
  Particles p;
  add(p, 0.5, 0.5, 0.30, 0.05, 2.0);
  add(p, 0.1, 0.9, 0.10, 0.05, 1.0);
  add(p, 0.7, 0.2, 0.55, 0.05, 3.0);
  const double A = 1.0 * 1.5;
  const Field f = run(p, 1.0, 1.5, mode(SelfGravityMode::slab));
  const double c = 2 * constants::pi * kG / A;
  EXPECT_NEAR(f.z[1], c * (2 * 5.0 + 1.0), 1e-12 * c);  // bottom: 5 kg above
  EXPECT_NEAR(f.z[0], c * (2 * 3.0 + 2.0), 1e-12 * c);
  EXPECT_NEAR(f.z[2], c * 3.0, 1e-12 * c);              // top: its own share only
}

// Two spheres 13 m apart, d = (3, 4, 12), in a box so large that the sheet terms are off:
// a_A = G m_B d / 13^3, a_B = -G m_A d / 13^3. A few roundings: 1e-12 relative.
TEST(SelfGravity, DirectPairIsNewton) {
  Particles p;
  add(p, 100, 200, 1, 0.1, 1000);
  add(p, 103, 204, 13, 0.1, 3000);
  SelfGravityOptions o = mode(SelfGravityMode::direct);
  o.far_field = false;
  o.subtract_tape_field = false;
  const Field f = run(p, 1e6, 1e6, o);
  const double d[3] = {3, 4, 12}, r3 = 13.0 * 13 * 13;
  const double aA = kG * 3000 / 169, aB = kG * 1000 / 169;
  const double fa[3] = {f.x[0], f.y[0], f.z[0]}, fb[3] = {f.x[1], f.y[1], f.z[1]};
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(fa[c], kG * 3000 * d[c] / r3, 1e-12 * aA);
    EXPECT_NEAR(fb[c], -kG * 1000 * d[c] / r3, 1e-12 * aB);
  }
  EXPECT_NEAR(std::sqrt(fa[0] * fa[0] + fa[1] * fa[1] + fa[2] * fa[2]), aA, 1e-12 * aA);
}

// Across the periodic boundary, with A stored a little outside [0, L) as the engine allows
// between rebuilds: the minimum image of B - A is (-0.8, 0.8, 0.5).
TEST(SelfGravity, DirectPairUsesMinimumImage) {
  Particles p;
  add(p, -0.01, 9.5, 1.0, 0.1, 1000);
  add(p, 9.19, 0.3, 1.5, 0.1, 3000);
  SelfGravityOptions o = mode(SelfGravityMode::direct);
  o.far_field = false;
  o.subtract_tape_field = false;
  const Field f = run(p, 10, 10, o);
  const double d[3] = {-0.8, 0.8, 0.5};
  const double r = std::sqrt(0.64 + 0.64 + 0.25), a = kG * 3000 / (r * r);
  EXPECT_NEAR(f.x[0], a * d[0] / r, 1e-12 * a);
  EXPECT_NEAR(f.y[0], a * d[1] / r, 1e-12 * a);
  EXPECT_NEAR(f.z[0], a * d[2] / r, 1e-12 * a);

  // The tape term alone: +2 pi G sigma_total on z, nothing on x, y (1e-12 of itself: the
  // difference of two numbers 3x larger loses less than one digit).
  o.subtract_tape_field = true;
  const Field g = run(p, 10, 10, o);
  const double tape = 2 * constants::pi * kG * 4000 / 100;
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(g.z[k] - f.z[k], tape, 1e-12 * tape);
    EXPECT_EQ(g.x[k], f.x[k]);
    EXPECT_EQ(g.y[k], f.y[k]);
  }
}

// One active particle (the other lofted): no pair, no far field (h = 0), only the tape term.
TEST(SelfGravity, DirectSingleParticleIsTapeTerm) {
  Particles p;
  add(p, 1, 1, 0.3, 0.1, 500);
  add(p, 1.1, 1, 0.5, 0.1, 1e9);
  p.lofted[1] = 1;
  const Field f = run(p, 4, 3, mode(SelfGravityMode::direct));
  const double tape = 2 * constants::pi * kG * 500 / 12;
  EXPECT_NEAR(f.z[0], tape, 1e-12 * tape);
  EXPECT_EQ(f.x[0], 0.0);
  EXPECT_EQ(f.y[0], 0.0);
  EXPECT_EQ(f.x[1], 0.0);
  EXPECT_EQ(f.z[1], 0.0);
}

// Far-field term against the closed form: a sheet of density m/(Lx Ly) with the
// minimum-image rectangle removed pulls with G sigma (2 pi - Omega), Omega = 4 atan(a b /
// (h sqrt(h^2 + a^2 + b^2))). The kernel keeps the series to h^3; its O(h^5) remainder at
// h = 0.5 m is 6.5e-5 (8 x 8 box) and 1.5e-4 (8 x 6) of the term, from the closed form, so
// 5e-4 is safe, and 13x tighter than the 0.65 % (square) the h^3 term itself contributes.
TEST(SelfGravity, FarFieldMatchesSolidAngle) {
  for (const auto& box : {std::array<double, 2>{8, 8}, std::array<double, 2>{8, 6}}) {
    const double Lx = box[0], Ly = box[1], h = 0.5, mB = 3000, mA = 1000;
    Particles p;
    add(p, 1, 1, 0.2, 0.1, mA);
    add(p, 3, 2, 0.2 + h, 0.1, mB);
    SelfGravityOptions o = mode(SelfGravityMode::direct);
    o.subtract_tape_field = false;
    const Field on = run(p, Lx, Ly, o);
    o.far_field = false;
    const Field off = run(p, Lx, Ly, o);
    const double a = Lx / 2, b = Ly / 2;
    const double omega = 4 * std::atan(a * b / (h * std::sqrt(h * h + a * a + b * b)));
    const double sheet = kG / (Lx * Ly) * (2 * constants::pi - omega);
    EXPECT_NEAR(on.z[0] - off.z[0], mB * sheet, 5e-4 * mB * sheet) << Lx << " x " << Ly;
    EXPECT_NEAR(on.z[1] - off.z[1], -mA * sheet, 5e-4 * mA * sheet) << Lx << " x " << Ly;
    EXPECT_EQ(on.x[0], off.x[0]);
  }
}

// Direct against slab on a wide layer of the seed box (8 x 8 m): three levels at z = 0.1,
// 0.35, 0.6 m, 700 particles each at uniform random (x, y). Levels make the slab exact
// (sigma_above is a step function) and keep every vertical pair distance >= 0.25 m, above the
// softening 2R = 0.08 m, so softening of unphysically overlapping random grains cannot bias the
// mean (in a continuous random layer it does, by ~(3/16) 2R/thickness at the faces).
//   - With the far field, the level means of (direct - slab) are zero up to sampling noise:
//     the tolerance is 4 standard errors of the level mean (SE ~0.18 % of 4 pi G sigma_total;
//     over 30 seeds the spread of the level means matched the SE and their mean was
//     0 +- 0.04 %) plus the far-field series remainder (< 1e-5, negligible).
//   - Without it, the truncated sum falls short by 0.900 (z_i - z_mean) / L of 4 pi G sigma
//     (self_gravity.cpp): +-2.8 % at the outer levels, 15 SE, so this checks both the size of
//     the truncation and that the far-field term removes it. Tolerance: 4 SE plus the cubic
//     term the linear estimate leaves out ((5/12)(h/a)^2 of it, < 2e-4).
//   - x, y level means are zero within 4 SE (~0.6 % each).
// The 20 x 20 m box of the issue was tried: there 2000 grains give SE ~0.45 % against a
// truncation of only 1.1 %, so the 8 m box tests more sharply.
TEST(SelfGravity, DirectMatchesSlabOnWideLayer) {
  const double L = 8.0, r = 0.04, m = 10.0;
  const double level[3] = {0.1, 0.35, 0.6}, zmean = 0.35;
  const std::size_t per = 700, n = 3 * per;
  Particles p = random_layer(n, L, 0, 1, r, m, m, 1);  // z replaced by the levels
  for (std::size_t k = 0; k < n; ++k) p.z[k] = level[k % 3];
  const Field slab = run(p, L, L, mode(SelfGravityMode::slab), 2);
  const Field dir = run(p, L, L, mode(SelfGravityMode::direct), 2);
  SelfGravityOptions o = mode(SelfGravityMode::direct);
  o.far_field = false;
  const Field trunc = run(p, L, L, o, 2);
  const double scale = 4 * constants::pi * kG * n * m / (L * L);
  auto mean_se = [&](int b, auto value) {
    double s = 0, s2 = 0;
    for (std::size_t k = b; k < n; k += 3) {
      const double v = value(k) / scale;
      s += v;
      s2 += v * v;
    }
    const double mean = s / per;
    return std::array<double, 2>{mean, std::sqrt((s2 / per - mean * mean) / per)};
  };
  for (int b = 0; b < 3; ++b) {
    const auto d = mean_se(b, [&](std::size_t k) { return dir.z[k] - slab.z[k]; });
    EXPECT_NEAR(d[0], 0.0, 4 * d[1]) << "level " << b;
    EXPECT_LT(d[1], 0.003);
    const double deficit = 0.9003163 * (level[b] - zmean) / L;  // 2 sqrt(2)/pi = 0.9003163
    const auto t = mean_se(b, [&](std::size_t k) { return trunc.z[k] - slab.z[k]; });
    EXPECT_NEAR(t[0], deficit, 4 * t[1] + 2e-4) << "level " << b;
    const auto x = mean_se(b, [&](std::size_t k) { return dir.x[k]; });
    const auto y = mean_se(b, [&](std::size_t k) { return dir.y[k]; });
    EXPECT_NEAR(x[0], 0.0, 4 * x[1]) << "level " << b;
    EXPECT_NEAR(y[0], 0.0, 4 * y[1]) << "level " << b;
  }
  EXPECT_GT(std::fabs(mean_se(0, [&](std::size_t k) { return trunc.z[k] - slab.z[k]; })[0]),
            0.02);
}

// Newton's third law: without the tape term (the only external part) the direct field
// conserves momentum, with or without the far field (odd in h). Roundoff of 600 x 600 sums
// of positive and negative terms: 1e-12 of sum m |a|.
TEST(SelfGravity, DirectConservesMomentum) {
  Particles p = random_layer(600, 3.0, 0.05, 0.8, 0.05, 1.0, 20.0, 7);
  for (std::size_t k = 0; k < p.size(); ++k) p.radius[k] = 0.03 + 0.0001 * (k % 50);
  for (bool far : {false, true}) {
    SelfGravityOptions o = mode(SelfGravityMode::direct);
    o.subtract_tape_field = false;
    o.far_field = far;
    const Field f = run(p, 3.0, 3.0, o, 2);
    double s[3] = {0, 0, 0}, a[3] = {0, 0, 0};
    for (std::size_t k = 0; k < p.size(); ++k) {
      s[0] += p.mass[k] * f.x[k]; a[0] += p.mass[k] * std::fabs(f.x[k]);
      s[1] += p.mass[k] * f.y[k]; a[1] += p.mass[k] * std::fabs(f.y[k]);
      s[2] += p.mass[k] * f.z[k]; a[2] += p.mass[k] * std::fabs(f.z[k]);
    }
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(s[c], 0.0, 1e-12 * a[c]) << "far " << far << " c " << c;
  }
}

// Both modes apply the same total force: sum m a_z = 2 pi G sigma_total M (the pair terms
// cancel in each, leaving the tape's mean field), whatever the heights.
TEST(SelfGravity, SlabAndDirectApplyTheSameTotalForce) {
  const Particles p = random_layer(500, 2.0, 0.05, 0.6, 0.05, 1.0, 5.0, 3);
  double M = 0;
  for (double m : p.mass) M += m;
  const double expect = 2 * constants::pi * kG * M * M / 4.0;
  for (SelfGravityMode md : {SelfGravityMode::slab, SelfGravityMode::direct}) {
    const Field f = run(p, 2.0, 2.0, mode(md));
    double s = 0;
    for (std::size_t k = 0; k < p.size(); ++k) s += p.mass[k] * f.z[k];
    EXPECT_NEAR(s, expect, 1e-11 * expect) << to_string(md);
  }
}

TEST(SelfGravity, ThreadCountDoesNotChangeResults) {
  const Particles p = random_layer(1501, 4.0, 0.05, 0.6, 0.05, 1.0, 5.0, 5);
  for (SelfGravityMode md : {SelfGravityMode::slab, SelfGravityMode::direct}) {
    const Field one = run(p, 4.0, 4.0, mode(md), 1);
    const Field two = run(p, 4.0, 4.0, mode(md), 2);
    const Field dflt = run(p, 4.0, 4.0, mode(md), 0);
    EXPECT_EQ(one.x, two.x);
    EXPECT_EQ(one.y, two.y);
    EXPECT_EQ(one.z, two.z);
    EXPECT_EQ(one.z, dflt.z);
  }
}

// A lofted particle gets zero and exerts nothing: the others see the same field as without
// it (up to the summation order, which the removal shifts).
TEST(SelfGravity, LoftedParticlesTakeNoPart) {
  Particles with = random_layer(40, 2.0, 0.05, 0.5, 0.05, 1.0, 5.0, 9);
  Particles without;
  for (std::size_t k = 0; k < with.size(); ++k)
    if (k != 17) add(without, with.x[k], with.y[k], with.z[k], with.radius[k], with.mass[k]);
  with.lofted[17] = 1;
  with.mass[17] = 1e6;
  for (SelfGravityMode md : {SelfGravityMode::slab, SelfGravityMode::direct}) {
    const Field a = run(with, 2.0, 2.0, mode(md));
    const Field b = run(without, 2.0, 2.0, mode(md));
    EXPECT_EQ(a.z[17], 0.0);
    EXPECT_EQ(a.x[17], 0.0);
    for (std::size_t k = 0, q = 0; k < with.size(); ++k) {
      if (k == 17) continue;
      EXPECT_NEAR(a.z[k], b.z[q], 1e-13 * std::fabs(b.z[q]) + 1e-25) << to_string(md) << " " << k;
      EXPECT_NEAR(a.x[k], b.x[q], 1e-13 * std::fabs(b.z[q]) + 1e-25);
      ++q;
    }
  }
}

TEST(SelfGravity, ParsesModeNames) {
  for (SelfGravityMode md : {SelfGravityMode::none, SelfGravityMode::slab, SelfGravityMode::direct,
                             SelfGravityMode::radial})
    EXPECT_EQ(parse_self_gravity_mode(to_string(md)), md);
  try {
    parse_self_gravity_mode("Slab");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "self-gravity mode 'Slab' is not known: valid choices are none, slab, direct, radial");
  }
  EXPECT_THROW(parse_self_gravity_mode(""), std::invalid_argument);
}

TEST(SelfGravity, RejectsBadInput) {
  Particles p = random_layer(5, 1.0, 0.1, 0.2, 0.05, 1, 2, 1);
  std::vector<double> ax, ay, az;
  auto message = [&](const Particles& q, double Lx, const SelfGravityOptions& o) {
    try {
      self_gravity_acceleration(q, Lx, 1.0, o, ax, ay, az, 1);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  const SelfGravityOptions slab = mode(SelfGravityMode::slab);
  EXPECT_EQ(message(p, 0.0, slab),
            "self_gravity_acceleration: box Lx = 0, Ly = 1 m is invalid: both must be finite "
            "and > 0");
  SelfGravityOptions soft = mode(SelfGravityMode::direct);
  soft.softening_fraction = 0;
  EXPECT_EQ(message(p, 1.0, soft),
            "self_gravity_acceleration: softening_fraction = 0 is invalid: must be finite and "
            "> 0 (1 = the sum of the radii)");
  SelfGravityOptions g = slab;
  g.G = -1;
  EXPECT_EQ(message(p, 1.0, g),
            "self_gravity_acceleration: G = -1 is invalid: must be finite and > 0 "
            "(m^3 kg^-1 s^-2)");
  Particles nan = p;
  nan.z[3] = std::nan("");
  EXPECT_EQ(message(nan, 1.0, slab),
            "self_gravity_acceleration: particle 3 has a non-finite position or a non-positive "
            "mass or radius");
  Particles short_mass = p;
  short_mass.mass.pop_back();
  EXPECT_EQ(message(short_mass, 1.0, slab),
            "self_gravity_acceleration: particle arrays have different sizes (x has 5)");
}
