// Normal contact law: restitution, reduced mass, energy conservation, parameter rules.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <utility>
#include <vector>

#include "components/dem/engine/contact_model.hpp"
#include "components/dem/engine/dem_params.hpp"
#include "components/dem/engine/dem_system.hpp"
#include "dem_test_util.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;
using tidesurf::dem::testing::free_space_params;
using tidesurf::dem::testing::run_through_contact;

namespace {

/// Head-on collision of spheres of radii r1, r2 at closing speed v; returns the measured
/// restitution (separation speed / approach speed).
double binary_restitution(double eps, double r1, double r2, double v, double N = 30,
                          ContactLaw law = ContactLaw::constant_stiffness, long* steps = nullptr) {
  DemParams p = free_space_params(eps, v);
  p.steps_per_collision = N;
  p.contact_law = law;
  p.mu_s = 0.0;  // head-on: no tangential motion anyway; keep the test purely normal
  const double gap = 0.3 * v * 1e-3;  // tiny gap: contact starts after a few steps
  std::vector<double> radii = {r1, r2};
  std::vector<Vec3> pos = {Vec3(1.0, 2.0, 1.0), Vec3(1.0 + r1 + r2 + gap, 2.0, 1.0)};
  if (law == ContactLaw::seed_table) {  // the table's reference pair is the smallest grains'
    radii.push_back(0.0596);
    pos.push_back(Vec3(3.0, 0.5, 3.0));  // far from both: a spectator
  }
  DemSystem s(p, radii, pos, 3000.0);
  s.set_velocity(0, Vec3(0.5 * v, 0, 0));
  s.set_velocity(1, Vec3(-0.5 * v, 0, 0));
  const long before = s.steps_taken();
  run_through_contact(s, 0, 1, 100000);
  if (steps) *steps = s.steps_taken() - before;
  return (s.velocity(1).x() - s.velocity(0).x()) / v;
}

/// The seed's grains: radii 5.96 and 17.86 cm, grain density 4.0 g/cm^3 (2.2 g/cm^3 bulk at
/// the paper's 45 % porosity), masses of the smallest and largest grain.
constexpr double kSeedRmin = 0.0596, kSeedRmax = 0.1786, kSeedRho = 4000.0;
double sphere_mass(double r) { return kSeedRho * 4.0 / 3.0 * constants::pi * r * r * r; }

}  // namespace

TEST(DemContact, DashpotFactorHasTheFactorTwo) {
  // C = -2 ln(eps) sqrt(k mu/(pi^2 + ln^2 eps)); for k = mu = 1, eps = 0.55:
  // ln 0.55 = -0.597837, so C = 1.195674 / sqrt(9.869604 + 0.357409) = 0.3738853.
  EXPECT_NEAR(dashpot_factor(1.0, 0.55), 0.3738853, 1e-7);
  EXPECT_DOUBLE_EQ(dashpot_factor(4.0, 0.9), 2.0 * dashpot_factor(1.0, 0.9));
  EXPECT_EQ(dashpot_factor(1.0, 1.0), 0.0);
}

// The discrete collision differs from the continuous one by the partial first and last steps
// (at most one step of dashpot impulse, ~ zeta pi / N of the momentum change) and by the
// O(dt^2) predictor error; at N = 30 that is a few tenths of a per cent, so 1% is a real
// check of the factor 2 (without it eps = 0.55 would come out 0.745, a 35% error).
TEST(DemContact, BinaryRestitutionEqualsEpsN) {
  for (double eps : {0.55, 0.9}) {
    const double e = binary_restitution(eps, 0.1, 0.1, 0.1);
    EXPECT_NEAR(e, eps, 0.01 * eps) << "eps_n = " << eps;
  }
}

TEST(DemContact, UnequalSpheresUseReducedMass) {
  // Different radii (mass ratio 3.4): only the reduced mass in C_n makes eps independent of
  // the size ratio.
  for (double eps : {0.55, 0.9}) {
    const double e = binary_restitution(eps, 0.0596, 0.09, 0.05);
    EXPECT_NEAR(e, eps, 0.01 * eps) << "eps_n = " << eps;
  }
}

TEST(DemContact, SphereDroppedOnFloorReboundsWithEpsN) {
  for (double eps : {0.55, 0.9}) {
    DemParams p = free_space_params(eps, 0.1);
    p.floor = true;
    p.mu_s = 0.0;
    const double R = 0.1;
    DemSystem s(p, {R}, {Vec3(1.0, 1.0, R + 1e-5)}, 3000.0);
    s.set_velocity(0, Vec3(0, 0, -0.1));
    // No gravity: the rebound speed is the restitution directly.
    bool touched = false;
    for (int k = 0; k < 100000; ++k) {
      s.step();
      if (s.contacts().floor_count()) touched = true;
      if (touched && !s.contacts().floor_count()) break;
    }
    EXPECT_NEAR(s.velocity(0).z() / 0.1, eps, 0.01 * eps) << "eps_n = " << eps;
  }
}

// eps = 1, no friction: the linear spring conserves energy up to the leapfrog residual left
// after the contact (the in-contact O((omega dt)^2) fluctuation of the shadow energy does not
// survive it). Measured on this oblique collision: |dE|/E = 3e-6 at N = 30, 2e-7 at N = 60,
// 5e-8 at N = 100, 2e-9 at N = 200 (about N^-4, thanks to the exact edge-step integrals). The
// 1e-6 bound therefore needs N >= 45; checked at N = 60.
TEST(DemContact, ElasticCollisionConservesEnergy) {
  DemParams p = free_space_params(1.0, 0.1);
  p.mu_s = p.mu_r = p.mu_t = 0.0;
  p.steps_per_collision = 60;
  DemSystem s(p, {0.1, 0.07}, {Vec3(1.0, 2.0, 1.0), Vec3(1.18, 2.02, 1.01)}, 3000.0);
  s.set_velocity(0, Vec3(0.05, 0.01, 0));
  s.set_velocity(1, Vec3(-0.05, 0, 0.003));
  const double e0 = s.kinetic_energy();
  run_through_contact(s, 0, 1, 200000);
  EXPECT_LT(std::fabs(s.kinetic_energy() - e0), 1e-6 * e0);
}

TEST(DemContact, StiffnessAndTimestepRules) {
  DemParams p;
  // m_max v^2/(0.01 R_min)^2 and (pi/30) sqrt(m_min/2/k_n), checked by hand.
  const ContactConstants c = derive_constants(p, 0.05, 0.2, 1.0, 64.0);
  EXPECT_NEAR(c.k_n, 64.0 * 0.02 * 0.02 / (5e-4 * 5e-4), 1e-6);
  EXPECT_NEAR(c.k_t, 2.0 / 7.0 * c.k_n, 1e-9);
  EXPECT_NEAR(c.dt, constants::pi / 30.0 * std::sqrt(0.5 / c.k_n), 1e-15);
  p.k_n = 1e6;
  p.dt = 1e-4;
  const ContactConstants d = derive_constants(p, 0.05, 0.2, 1.0, 64.0);
  EXPECT_EQ(d.k_n, 1e6);
  EXPECT_EQ(d.dt, 1e-4);
  p.eps_n = 1.5;
  EXPECT_THROW(validate(p), std::invalid_argument);
}

// The force loop applies the contact law's common case vectorised (contact_kernel_t<true>)
// and redoes every contact it flags as rare with the full law. That is only right if, for
// every contact not flagged, the common case gives the full law's bits, and if every contact
// that takes a rare branch of the full law is flagged. Checked on random contacts spread over
// all the branches: resting and sliding springs, capped rolling and twisting, turning contact
// frames (spring rescale), first and last overlapping steps (edges), fresh and old histories.
TEST(DemContact, CommonCaseMatchesTheFullLawBitForBitAndFlagsEveryRareBranch) {
  KernelConstants c{1.0e5, 2.857e4, 0.37, 0.37, 1.0, 1.05, 1.3, 0.7, 4.3e-4};
  std::uint64_t state = 12345;
  auto uniform = [&state]() {  // xorshift: the same sequence everywhere
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  auto range = [&](double a, double b) { return a + (b - a) * uniform(); };
  int common = 0, rare = 0, rare_edges = 0, rare_other = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    double n[3] = {range(-1, 1), range(-1, 1), range(-1, 1)};
    const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& a : n) a /= nn;
    const double scale = std::pow(10.0, range(-9, -3));  // relative speeds 1e-9 .. 1e-3 m/s
    const double vrel[3] = {range(-1, 1) * scale, range(-1, 1) * scale, range(-1, 1) * scale};
    const double wrel[3] = {range(-1, 1) * scale * 10, range(-1, 1) * scale * 10,
                            range(-1, 1) * scale * 10};
    // Overlaps from a fraction of one step's travel (edges) to resting loads.
    const double x = uniform() < 0.1 ? range(0, 2) * scale * c.dt : std::pow(10.0, range(-10, -5));
    ContactHistory h0{{0, 0, 0}, {0, 0, 0}, 0};
    if (uniform() < 0.8) {  // an old contact: springs loaded, some nearly in the tangent plane
      const double hs = std::pow(10.0, range(-12, -6)), hr = std::pow(10.0, range(-12, -6));
      for (int a = 0; a < 3; ++a) {
        h0.s[a] = range(-1, 1) * hs;
        h0.r[a] = range(-1, 1) * hr;
      }
      if (uniform() < 0.7)  // mostly tangential already: the common, no-rescale case
        for (double* v : {h0.s, h0.r}) {
          const double vn = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
          for (int a = 0; a < 3; ++a) v[a] -= vn * n[a];
        }
      h0.q = range(-1, 1) * std::pow(10.0, range(-12, -6));
    }
    // Every other contact with the seed table's per-pair stiffness (k ~ mu, mu_ref 1.8 kg).
    const double mu = range(1.0, 20.0), Rr = range(0.03, 0.09);
    const PairScale ps = pair_scale(mu, trial % 2 ? 0.0 : 1.8);
    const bool edges = uniform() < 0.9, was = uniform() < 0.8;
    ContactHistory hc = h0, hf = h0;
    double Fc[3], Mc[3], Ff[3], Mf[3];
    bool flagged = false, unused = false;
    const double rc =
        contact_kernel_t<true>(c, n, x, vrel, wrel, ps.stiffness, ps.damping, Rr, edges, was, hc, Fc,
                               Mc, flagged);
    const double rf =
        contact_kernel_t<false>(c, n, x, vrel, wrel, ps.stiffness, ps.damping, Rr, edges, was, hf, Ff,
                                Mf, unused);
    if (flagged) {
      ++rare;
      (edges && edge_fraction(x, n[0] * vrel[0] + n[1] * vrel[1] + n[2] * vrel[2], c.dt, was) > 0
           ? rare_edges
           : rare_other)++;
      continue;
    }
    ++common;
    const auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
    bool all_same = same(rc, rf);
    for (int a = 0; a < 3; ++a)
      all_same = all_same && same(Fc[a], Ff[a]) && same(Mc[a], Mf[a]) && same(hc.s[a], hf.s[a]) &&
                 same(hc.r[a], hf.r[a]);
    all_same = all_same && same(hc.q, hf.q);
    ASSERT_TRUE(all_same) << "trial " << trial << ": the common case differs from the full law";
  }
  // The sample reaches both sides, and rare contacts for more than the edge step.
  EXPECT_GT(common, 5000);
  EXPECT_GT(rare_edges, 100);
  EXPECT_GT(rare_other, 1000);
  std::printf("common %d, rare %d (edge %d, other %d)\n", common, rare, rare_edges, rare_other);
}

// Kim et al. 2023, Table 1: "For any 2-particle interaction: C_n = C_t in [9.78, 263] kg/s".
// The table's ends are the two smallest and the two largest grains; their ratio 26.9 is the
// mass ratio (17.86/5.96)^3, so C ~ mu and k_n ~ mu (docs/dem.md "The seed's contact").
TEST(DemContact, SeedTableGivesTheTablesDampingForTheExtremePairs) {
  DemParams p;
  p.contact_law = ContactLaw::seed_table;
  const double m_min = sphere_mass(kSeedRmin), m_max = sphere_mass(kSeedRmax);
  const ContactConstants c = derive_constants(p, kSeedRmin, kSeedRmax, m_min, m_max);
  auto damping = [&](double mu, double alpha) { return alpha * pair_scale(mu, c.mu_ref).damping; };
  const double small = 0.5 * m_min, large = 0.5 * m_max;
  EXPECT_NEAR(damping(small, c.alpha_n), 9.78, 0.005);   // C_n, 3 digits
  EXPECT_NEAR(damping(small, c.alpha_t), 9.78, 0.005);   // C_t = C_n
  EXPECT_NEAR(damping(large, c.alpha_n), 263.0, 0.5);
  EXPECT_NEAR(damping(large, c.alpha_t), 263.0, 0.5);
  // zeta = 0.1869 for eps = 0.55; w0 = 9.78 / (2 zeta mu_min) = 14.7 rad/s for every pair;
  // k_n 386 N/m (two smallest) to 10,390 N/m (two largest); dt = (pi/30)/w0 = 7.1 ms.
  EXPECT_NEAR(damping_ratio(0.55), 0.1869, 5e-5);
  const double w0 = std::sqrt(c.k_n / c.mu_ref);
  EXPECT_NEAR(w0, 14.75, 0.01);
  EXPECT_NEAR(c.k_n, 386.0, 1.0);
  EXPECT_NEAR(c.k_n * pair_scale(large, c.mu_ref).stiffness, 10390.0, 30.0);
  EXPECT_NEAR(c.dt, constants::pi / 30.0 / w0, 1e-12);
  EXPECT_NEAR(c.dt, 7.10e-3, 0.01e-3);
  // A constant k_n would give a ratio of only sqrt(26.9) = 5.2 between the table's ends.
  EXPECT_NEAR(damping(large, c.alpha_n) / damping(small, c.alpha_n), m_max / m_min, 1e-9);
  EXPECT_NEAR(pair_scale(large, 0.0).damping / pair_scale(small, 0.0).damping,
              std::sqrt(m_max / m_min), 1e-9);
  EXPECT_THROW(parse_contact_law("seed"), std::invalid_argument);
  EXPECT_EQ(parse_contact_law(to_string(ContactLaw::seed_table)), ContactLaw::seed_table);
}

// The table's contact rebounds with eps_n = 0.55 for small-small, large-large and small-large
// pairs (each pair's own k and C), and every pair's contact lasts the same time,
// pi / (w0 sqrt(1 - zeta^2)) = 0.217 s, about 30.5 steps: one natural frequency. 1 % as for
// the constant law (the same integrator and edge-step correction).
TEST(DemContact, SeedTableRestitutionForSmallLargeAndMixedPairs) {
  const double v = 0.005;  // a grain sliding a few cm at Apophis' gravity
  long steps_ref = -1;
  for (auto [r1, r2] : {std::pair{kSeedRmin, kSeedRmin}, std::pair{kSeedRmax, kSeedRmax},
                        std::pair{kSeedRmin, kSeedRmax}}) {
    long steps = 0;
    const double e = binary_restitution(0.55, r1, r2, v, 30, ContactLaw::seed_table, &steps);
    EXPECT_NEAR(e, 0.55, 0.01 * 0.55) << "radii " << r1 << ", " << r2;
    if (steps_ref < 0) steps_ref = steps;
    EXPECT_NEAR(static_cast<double>(steps), static_cast<double>(steps_ref), 1.0)
        << "contact length in steps, radii " << r1 << ", " << r2;
  }
  EXPECT_NEAR(static_cast<double>(steps_ref), 30.5, 2.0);
}

// On the floor (mu = m) the table's law has the same frequency and restitution.
TEST(DemContact, SeedTableGrainOnTheFloorReboundsWithEpsN) {
  for (double R : {kSeedRmin, kSeedRmax}) {
    DemParams p = free_space_params(0.55, 0.005);
    p.contact_law = ContactLaw::seed_table;
    p.floor = true;
    p.mu_s = 0.0;
    // The smallest grain (the table's reference) far away, at rest above the floor.
    DemSystem s(p, {R, kSeedRmin}, {Vec3(1.0, 1.0, R + 1e-6), Vec3(3.0, 3.0, 1.0)}, kSeedRho);
    s.set_velocity(0, Vec3(0, 0, -0.005));
    bool touched = false;
    for (int k = 0; k < 100000; ++k) {
      s.step();
      if (s.contacts().floor_count()) touched = true;
      if (touched && !s.contacts().floor_count()) break;
    }
    EXPECT_NEAR(s.velocity(0).z() / 0.005, 0.55, 0.01 * 0.55) << "R = " << R;
  }
}

// A capped spring keeps its stretch (shortened to cap/k if longer) instead of taking the whole
// capped force: contacts only dissipate. Measured on these 200 random oblique collisions of
// spinning grains (5.96-17.9 cm, friction on, N = 30): the largest in-contact excess of
// (KE + elastic) over the initial kinetic energy is 0 (the earlier rule, which stored the
// dashpot's share of a capped force in the spring, reached +27 % of it, and +10 % tripped the
// energy check with sliding friction alone). The collisions must dissipate more with friction
// than without, so the springs did slide.
TEST(DemContact, FrictionalCollisionsNeverGainEnergy) {
  auto worst_of = [](bool friction, double* dissipated) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    double worst = -1, mean_after = 0;
    int touched_all = 0;
    for (int trial = 0; trial < 200; ++trial) {
      DemParams p = free_space_params(0.55, 0.1);
      if (!friction) p.mu_s = p.mu_r = p.mu_t = 0.0;
      const double r0 = 0.0596 + 0.119 * 0.5 * (u(rng) + 1), r1 = 0.0596 + 0.119 * 0.5 * (u(rng) + 1);
      const Vec3 off(r0 + r1 + 0.01, 0.5 * (r0 + r1) * u(rng), 0.5 * (r0 + r1) * u(rng));
      DemSystem s(p, {r0, r1}, {Vec3(1.0, 2.0, 1.0), Vec3(1.0, 2.0, 1.0) + off}, 4000.0);
      s.set_velocity(0, Vec3(0.05, 0.02 * u(rng), 0.02 * u(rng)));
      s.set_velocity(1, Vec3(-0.05, 0.02 * u(rng), 0.02 * u(rng)));
      s.set_spin(0, Vec3(u(rng), u(rng), u(rng)));
      s.set_spin(1, Vec3(u(rng), u(rng), u(rng)));
      const double e0 = s.kinetic_energy();
      bool touched = false;
      for (long k = 0; k < 20000; ++k) {
        s.step();  // the engine's energy check would throw at +10 %
        worst = std::max(worst, (s.kinetic_energy() + s.elastic_energy() - e0) / e0);
        const bool now = s.contacts().history(0, 1) != nullptr;
        touched |= now;
        if (touched && !now) break;
      }
      touched_all += touched;
      mean_after += (e0 - s.kinetic_energy()) / e0 / 200.0;
    }
    EXPECT_EQ(touched_all, 200);
    *dissipated = mean_after;
    return worst;
  };
  double lost_frictional = 0, lost_smooth = 0;
  const double frictional = worst_of(true, &lost_frictional), smooth = worst_of(false, &lost_smooth);
  std::printf("largest in-contact energy excess: %.3g (friction), %.3g (none); mean loss %.4f, %.4f\n",
              frictional, smooth, lost_frictional, lost_smooth);
  EXPECT_LE(frictional, 1e-12);
  EXPECT_LE(smooth, 1e-12);
  EXPECT_GT(lost_frictional, lost_smooth + 0.005) << "the friction must have done work";
}
