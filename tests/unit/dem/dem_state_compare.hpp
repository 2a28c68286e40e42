// Bit-for-bit comparison of two DEM states, for the determinism tests (thread counts, resumed
// runs). Engine headers only, so that test_dem_engine_alone (which links the engine alone)
// uses it too.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "components/dem/engine/dem_system.hpp"

namespace tidesurf::dem::testing {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

/// Time, step count, positions, velocities, spins, forces, cell indices, contact count and
/// floor histories identical to the bit.
inline void expect_identical(const DemSystem& a, const DemSystem& b) {
  const Particles& p = a.particles();
  const Particles& q = b.particles();
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.steps_taken(), b.steps_taken());
  EXPECT_TRUE(same_bits(p.x, q.x) && same_bits(p.y, q.y) && same_bits(p.z, q.z));
  EXPECT_TRUE(same_bits(p.vx, q.vx) && same_bits(p.vy, q.vy) && same_bits(p.vz, q.vz));
  EXPECT_TRUE(same_bits(p.wx, q.wx) && same_bits(p.wy, q.wy) && same_bits(p.wz, q.wz));
  EXPECT_TRUE(same_bits(p.fx, q.fx) && same_bits(p.tz, q.tz));
  EXPECT_TRUE(same_bits(p.ix, q.ix) && same_bits(p.iy, q.iy));
  EXPECT_EQ(a.contacts().touching_count(), b.contacts().touching_count());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const ContactHistory& h = a.contacts().floor_history[i];
    const ContactHistory& g = b.contacts().floor_history[i];
    ASSERT_EQ(std::memcmp(&h, &g, sizeof h), 0) << "floor history of particle " << i;
  }
}

/// The resume check: `make()` run 2 T steps straight, and run T steps, saved to `path`, loaded,
/// given `field` again (not stored) and run T more, end in identical states. Returns the
/// straight run, for the caller to assert that it exercised what it tests.
template <class Make, class Field>
DemSystem expect_resume_is_bit_identical(Make make, Field field, long T, const std::string& path) {
  DemSystem straight = make();
  straight.step(2 * T);
  DemSystem first = make();
  first.step(T);
  first.save(path);
  DemSystem resumed = DemSystem::load(path);
  std::remove(path.c_str());
  resumed.set_acceleration(field);
  resumed.step(T);
  expect_identical(straight, resumed);
  return straight;
}

}  // namespace tidesurf::dem::testing
