// The seed's preparation: the radial (shell-theorem) field of a free pile against direct
// summation, and a small rubble pile collapsed, carved and laid on the plane.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "components/dem/patch/bed_builder.hpp"
#include "components/dem/patch/rubble_pile.hpp"
#include "components/dem/engine/self_gravity.hpp"
#include "framework/angles.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

namespace {
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
}  // namespace

// The shell theorem stands in for a tree code because the pile is nearly spherical. Checked
// against direct Newtonian summation over 3000 random points filling a sphere: the mean
// radial pull in each of 4 shells (0.3-1 R) agrees within 3 % (Poisson noise of a shell's
// mean, measured ~1 %), and the direct field points inward within 30 deg for 90 % of the points
// (85 % within 20 deg: the nearest neighbours' pull).
TEST(RubblePile, RadialFieldMatchesDirectSummationOnASphere) {
  const std::size_t n = 3000;
  const double R = 2.0, G = 6.674e-11;
  std::mt19937_64 rng(5);
  Particles p;
  p.resize(n);
  const Vec3 c(10.0, 10.0, 10.0);
  for (std::size_t k = 0; k < n; ++k) {
    Vec3 u;
    do u = Vec3(2 * uniform(rng) - 1, 2 * uniform(rng) - 1, 2 * uniform(rng) - 1);
    while (u.squaredNorm() > 1.0);
    const Vec3 x = c + R * u;
    p.x[k] = x.x(); p.y[k] = x.y(); p.z[k] = x.z();
    p.mass[k] = 1.0 + uniform(rng);
    p.radius[k] = 1e-3;
  }
  SelfGravityOptions o;
  o.mode = SelfGravityMode::radial;
  o.G = G;
  std::vector<double> ax, ay, az;
  self_gravity_acceleration(p, 40.0, 40.0, o, ax, ay, az, 1);
  Vec3 com = Vec3::Zero();
  double M = 0;
  for (std::size_t k = 0; k < n; ++k) {
    com += p.mass[k] * Vec3(p.x[k], p.y[k], p.z[k]);
    M += p.mass[k];
  }
  com /= M;
  double radial_sum[4] = {0, 0, 0, 0}, direct_sum[4] = {0, 0, 0, 0};
  int aligned = 0, counted = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 xi(p.x[i], p.y[i], p.z[i]);
    Vec3 direct = Vec3::Zero();
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const Vec3 d = Vec3(p.x[j], p.y[j], p.z[j]) - xi;
      direct += G * p.mass[j] * d / std::pow(d.norm(), 3);
    }
    const Vec3 r = xi - com;
    const double rr = r.norm() / R;
    if (rr < 0.3) continue;
    const int shell = std::min(3, static_cast<int>((rr - 0.3) / 0.7 * 4));
    const Vec3 radial(ax[i], ay[i], az[i]);
    radial_sum[shell] += -radial.dot(r.normalized());
    direct_sum[shell] += -direct.dot(r.normalized());
    ++counted;
    if (direct.normalized().dot(-r.normalized()) > std::cos(deg_to_rad(30.0))) ++aligned;
  }
  for (int s = 0; s < 4; ++s) {
    ASSERT_GT(direct_sum[s], 0.0);
    EXPECT_NEAR(radial_sum[s] / direct_sum[s], 1.0, 0.03) << "shell " << s;
  }
  EXPECT_GT(aligned, 0.9 * counted);
}

// Newton's field exerts no net force on the pile; the bare shell field does on a lumpy one (an
// outer grain pulls the inner mass, which does not pull back), and before 12-21 it drove a
// 2000-grain pile off at a constant acceleration whose kinetic energy never came to rest.
TEST(RubblePile, RadialFieldHasNoNetForce) {
  const std::size_t n = 500;
  std::mt19937_64 rng(9);
  Particles p;
  p.resize(n);
  for (std::size_t k = 0; k < n; ++k) {  // a lopsided cloud: a sphere and a clump beside it
    Vec3 u;
    do u = Vec3(2 * uniform(rng) - 1, 2 * uniform(rng) - 1, 2 * uniform(rng) - 1);
    while (u.squaredNorm() > 1.0);
    const Vec3 x = (k % 5 == 0 ? Vec3(12.5, 10, 10) + 0.3 * u : Vec3(10, 10, 10) + 2.0 * u);
    p.x[k] = x.x(); p.y[k] = x.y(); p.z[k] = x.z();
    p.mass[k] = 1.0 + uniform(rng);
    p.radius[k] = 1e-3;
  }
  SelfGravityOptions o;
  o.mode = SelfGravityMode::radial;
  o.G = 1.0;
  std::vector<double> ax, ay, az;
  self_gravity_acceleration(p, 40.0, 40.0, o, ax, ay, az, 1);
  Vec3 F = Vec3::Zero();
  double pull = 0;  // the scale: the sum of the grains' own pulls
  for (std::size_t k = 0; k < n; ++k) {
    F += p.mass[k] * Vec3(ax[k], ay[k], az[k]);
    pull += p.mass[k] * Vec3(ax[k], ay[k], az[k]).norm();
  }
  ASSERT_GT(pull, 0.0);
  EXPECT_LT(F.norm(), 1e-12 * pull);
}

// A pile of 600 grains (5-8 cm) collapsed under a radial field 1e4 times Newton's (so that it
// takes seconds, not hours), carved as 2 x 2 columns of a 1.2 m patch and laid on the plane.
TEST(RubblePile, SmallPileIsCarvedIntoASettledPeriodicBed) {
  DemParams p;
  p.Lx = p.Ly = 1.2;
  p.contact_law = ContactLaw::seed_table;
  p.seed_damping_min = 15.0;  // w0 ~ 50 rad/s: the strong test field's impacts overlap < 2 % R
  BedSpec spec;
  spec.preparation = BedPreparation::carved;
  spec.r_min = 0.05;
  spec.r_max = 0.08;
  spec.grain_density = 3000.0;
  spec.count = 240;
  spec.pile.count = 600;
  spec.pile.max_free_fall_times = 6.0;
  spec.pile.G = 6.674e-7;
  spec.stage_gravity = {1e-2};
  spec.pile.settle_max_time = 60.0;
  BedReport rep;
  DemSystem s = build_bed(p, spec, 3, &rep);
  std::printf("%s", rep.stages.c_str());
  EXPECT_NE(rep.stages.find("carved: 2 x 2 copies"), std::string::npos) << rep.stages;
  EXPECT_EQ(s.size(), 240u);  // the grains dropped at the periodic sides are made up for
  EXPECT_GT(s.constants().mu_ref, 0.0);  // the table's law survived the tiling
  // A random packing of the pile's interior, laid on the plane and at rest.
  EXPECT_GT(rep.packing_fraction, 0.45);
  EXPECT_LT(rep.packing_fraction, 0.66);
  EXPECT_TRUE(rep.at_rest()) << rep.stages;
  EXPECT_LT(s.max_overlap_ratio(), 0.01);
  for (std::size_t k = 0; k < s.size(); ++k) EXPECT_GE(s.position(k).z(), 0.9 * s.radius(k));
}

TEST(RubblePile, ColumnWiderThanThePileIsRefused) {
  DemParams p;
  p.contact_law = ContactLaw::seed_table;
  p.seed_damping_min = 15.0;
  RubblePileSpec spec;
  spec.count = 200;
  spec.G = 6.674e-7;
  spec.max_free_fall_times = 4.0;
  const RadiusSampler sample = [](std::size_t n) { return std::vector<double>(n, 0.06); };
  const DemSystem pile = build_rubble_pile(p, sample, 3000.0, spec, 1);
  EXPECT_THROW(carve_patch(pile, 3.0, 50), std::invalid_argument);
  EXPECT_NO_THROW(carve_patch(pile, 0.4, 20));
}
