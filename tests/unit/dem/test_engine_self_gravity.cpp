// The self-gravity field inside the engine: applied in both half kicks, counted in the work
// of the energy check, and recomputed identically after a checkpoint.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "components/dem/engine/dem_system.hpp"
#include "dem_test_util.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

// One free sphere: the slab field of a lone grain is its own share of the layer the tape
// would hold, 2 pi G m / (Lx Ly), upward (self_gravity.hpp). Under g0 downward it falls with
// the constant a = -g0 + 2 pi G m / A, and leapfrog is exact for a constant acceleration:
// z(t) = z0 + a t^2 / 2 to rounding.
TEST(DemSelfGravity, LoneGrainFallsWithTheSlabCorrectedAcceleration) {
  DemParams p = tidesurf::dem::testing::free_space_params();
  DemSystem s(p, {0.1}, {Vec3(2, 2, 1.0)}, 3000.0);
  const double g0 = 1e-3;
  s.set_acceleration([g0](double) { return Vec3(0, 0, -g0); });
  SelfGravityOptions o;
  o.mode = SelfGravityMode::slab;
  // A large G makes the field half of g0, so a wrong sign or factor shows at once.
  const double A = p.Lx * p.Ly;
  o.G = 0.5 * g0 * A / (2 * constants::pi * s.mass(0));
  s.set_self_gravity(o);
  EXPECT_NEAR(s.self_gravity().acceleration(0).z(), 0.5 * g0, 1e-15);
  const double a = -g0 + 0.5 * g0;
  s.advance_to(5.0);
  const double t = s.time();
  EXPECT_NEAR(s.position(0).z(), 1.0 + 0.5 * a * t * t, 1e-12);
  EXPECT_NEAR(s.velocity(0).z(), a * t, 1e-14);
  // The energy account includes the field's work: KE = (work of g0 + work of the field).
  EXPECT_NEAR(s.kinetic_energy(), s.energy_account().work, 1e-12 * s.kinetic_energy());
}

// A stirred, falling column with the direct field: rebuilds recompute it, and a resumed run
// recomputes exactly the field of the uninterrupted one (from the rebuild positions, which
// the checkpoint holds), so the two end bitwise identical. The energy check (at its default
// tolerance) would stop the run if the field's work were missing from the account.
TEST(DemSelfGravity, DirectFieldResumesBitIdentically) {
  auto make = [] {
    DemSystem s = tidesurf::dem::testing::random_column(120, 11, 1.0);
    s.set_acceleration([](double) { return Vec3(0.1, 0, -2.0); });
    return s;
  };
  SelfGravityOptions o;
  o.mode = SelfGravityMode::direct;
  o.G = 1e-2;  // ~0.1-1 m/s^2 between these grains: strong enough to matter
  DemSystem straight = make();
  straight.set_self_gravity(o);
  straight.step(6000);
  ASSERT_GT(straight.rebuild_count(), 5);
  ASSERT_GT(straight.self_gravity().acceleration(0).norm(), 1e-3);

  DemSystem first = make();
  first.set_self_gravity(o);
  first.step(3000);
  const std::string path = ::testing::TempDir() + "dem_sg_resume.bin";
  first.save(path);
  DemSystem resumed = DemSystem::load(path);
  std::remove(path.c_str());
  resumed.set_acceleration([](double) { return Vec3(0.1, 0, -2.0); });
  resumed.set_self_gravity(o);
  resumed.step(3000);
  for (std::size_t i = 0; i < straight.size(); ++i) {
    const Vec3 a = straight.position(i), b = resumed.position(i);
    ASSERT_EQ(std::memcmp(a.data(), b.data(), 3 * sizeof(double)), 0) << "grain " << i;
  }
  // And the field changed the outcome (it is applied at all).
  DemSystem plain = make();
  plain.step(6000);
  EXPECT_GT((plain.position(0) - straight.position(0)).norm(), 1e-6);
}
