// The DEM engine as a library: this program links tidesurf_dem_engine alone (with GoogleTest),
// not the framework, VTK or yaml-cpp (tests/CMakeLists.txt), so it builds only while the
// engine needs nothing of them. It uses the engine as a program outside tidesurf would: a
// DemSystem made from radii and positions, stepped, saved and loaded back.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "components/dem/engine/dem_system.hpp"
#include "tests/unit/dem/dem_state_compare.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

namespace {

/// 27 spheres of 5-7 cm on a 3 x 3 x 3 lattice (no overlap) over the floor of a 1.2 m
/// periodic box, with a deterministic stir, falling under a tilted field.
Vec3 field(double t) { return Vec3(0.2 * std::cos(3.0 * t), 0.1, -2.0); }

DemSystem lattice() {
  DemParams p;
  p.Lx = p.Ly = 1.2;
  p.expected_speed = 1.0;
  p.max_overlap_fraction = 0.03;
  std::vector<double> radii;
  std::vector<Vec3> pos;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        radii.push_back(0.05 + 0.01 * ((i + 2 * j + k) % 3));
        pos.emplace_back(0.2 + 0.4 * i, 0.2 + 0.4 * j, 0.1 + 0.16 * k);
      }
  DemSystem s(p, radii, pos, 3000.0);
  for (std::size_t i = 0; i < s.size(); ++i)
    s.set_velocity(i, 0.2 * Vec3(std::sin(1.3 * i), std::cos(2.1 * i), std::sin(0.7 * i + 1)));
  s.set_acceleration(field);
  return s;
}

}  // namespace

TEST(DemEngineAlone, SavedAndLoadedRunContinuesBitIdentically) {
  const DemSystem straight = tidesurf::dem::testing::expect_resume_is_bit_identical(
      lattice, field, 3000, ::testing::TempDir() + "dem_engine_alone.bin");
  EXPECT_GT(straight.contacts().floor_count(), 0u);  // the grains landed: contacts were exercised
}

TEST(DemEngineAlone, SphereAtRestOnTheFloorSinksByItsWeightOverTheStiffness) {
  // The normal law is a linear spring and a dashpot; at rest the dashpot is idle, so the
  // overlap is m g / k_n (constant stiffness: the default law, floor pair scale 1).
  DemParams p;
  p.Lx = p.Ly = 1.0;
  p.k_n = 2.0e4;
  const double R = 0.1, rho = 2000.0, g = 1.5;
  DemSystem s(p, {R}, {Vec3(0.5, 0.5, R)}, rho);
  s.set_acceleration([g](double) { return Vec3(0, 0, -g); });
  const double m = s.particles().mass[0];
  const double period = 2 * 3.14159265358979323846 * std::sqrt(m / p.k_n);
  s.advance_to(40 * period);  // eps_n = 0.55: the amplitude falls ~eps_n^2 = 0.3 per period
  const double overlap = R - s.particles().z[0];
  const double expected = m * g / p.k_n;
  EXPECT_NEAR(overlap, expected, 1e-9 * expected) << "overlap " << overlap << " m";
  EXPECT_LT(std::abs(s.particles().vz[0]), 1e-12);
}
