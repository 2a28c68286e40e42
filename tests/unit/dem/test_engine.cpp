// Engine properties: periodic boundaries, thread-count independence, bitwise checkpoint
// resume, renumbering in space, safety stops, lofting, bed-file errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>

#include "components/dem/patch/bed_builder.hpp"
#include "components/dem/engine/dem_system.hpp"
#include "dem_state_compare.hpp"
#include "dem_test_util.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;
using tidesurf::dem::testing::expect_identical;

namespace {

/// A random column of `n` spheres (radii 5-8 cm) in a 1.2 m periodic box, stirred and
/// dropped under a strong tilted field (so the test is short): grains collide, form lasting
/// contacts on the floor, rebuild the Verlet list and cross the periodic boundaries.
Vec3 column_field(double t) { return Vec3(0.3 * std::cos(5.0 * t), 0.2, -2.0); }

DemSystem falling_column(std::size_t n = 200) {
  DemSystem s = tidesurf::dem::testing::random_column(n, 7, 1.0);
  for (std::size_t i = 0; i < n; ++i)  // deterministic stirring
    s.set_velocity(i, 0.3 * Vec3(std::sin(1.3 * i), std::cos(2.1 * i), std::sin(0.7 * i + 1)));
  s.set_acceleration(column_field);
  return s;
}

}  // namespace

TEST(DemEngine, ResultsDoNotDependOnThreadCount) {
  // Let the column land single-threaded, then continue one copy on 1 thread and one on 2
  // (the copy shares nothing: all state is in value members).
  DemSystem one = falling_column();
  one.set_threads(1);
  one.step(13000);
  DemSystem two = one;
  two.set_threads(2);
  const auto rebuilds0 = one.rebuild_count();
  one.step(1500);
  two.step(1500);
  ASSERT_GT(one.contacts().touching_count(), 60u);  // the test exercised contacts
  ASSERT_GT(one.rebuild_count() - rebuilds0, 3);
  expect_identical(one, two);
}

// The seed table's law (k_n ~ reduced mass) through a checkpoint: the per-pair constants are
// rebuilt from the file's reference mass, and the run goes on bit for bit. A stiffer table
// (C_min 300 kg/s: w0 ~ 1000 rad/s) keeps this strongly driven column's overlaps small.
TEST(DemEngine, SeedTableCheckpointResumeIsBitIdentical) {
  auto seed_column = []() {
    DemSystem s = falling_column();
    DemParams p = s.params();
    p.contact_law = ContactLaw::seed_table;
    p.seed_damping_min = 300.0;
    const ContactConstants& c = s.constants();
    s.set_contact(derive_constants(p, c.r_min, c.r_max, c.m_min, c.m_max));
    return s;
  };
  const long T = 4000;
  DemSystem straight = seed_column();
  ASSERT_GT(straight.constants().mu_ref, 0.0);
  straight.step(2 * T);
  DemSystem first = seed_column();
  first.step(T);
  const std::string path = ::testing::TempDir() + "dem_resume_seed.bin";
  first.save(path);
  DemSystem resumed = DemSystem::load(path);
  EXPECT_EQ(resumed.constants().mu_ref, first.constants().mu_ref);
  EXPECT_EQ(resumed.params().contact_law, ContactLaw::seed_table);
  resumed.set_acceleration(column_field);
  resumed.step(T);
  ASSERT_GT(straight.contacts().touching_count(), 40u);  // the test exercised contacts
  expect_identical(straight, resumed);
  std::remove(path.c_str());
}

TEST(DemEngine, CheckpointResumeIsBitIdentical) {
  const DemSystem straight = tidesurf::dem::testing::expect_resume_is_bit_identical(
      [] { return falling_column(); }, column_field, 8000, ::testing::TempDir() + "dem_resume.bin");
  EXPECT_GT(straight.contacts().touching_count(), 60u);  // the test exercised contacts
}

/// Mean index distance |i - j| over the touching pairs (how far apart partners are in memory).
double mean_partner_distance(const DemSystem& s) {
  double sum = 0;
  long count = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j)
      if (s.contacts().history(i, j)) {
        sum += static_cast<double>(j - i);
        ++count;
      }
  return count ? sum / static_cast<double>(count) : 0.0;
}

TEST(DemEngine, SortingInSpaceKeepsTheStateAndBringsPartnersTogether) {
  DemSystem before = falling_column();
  before.step(14500);  // landed: lasting contacts with tangential, rolling, twisting history
  {  // numbered at random (the column is placed layer by layer, so its own order is near-sorted)
    std::vector<std::size_t> shuffle(before.size());
    for (std::size_t k = 0; k < shuffle.size(); ++k) shuffle[k] = k;
    std::mt19937_64 rng(3);
    std::shuffle(shuffle.begin(), shuffle.end(), rng);
    before.reorder(shuffle);
  }
  DemSystem sorted = before;
  const std::vector<std::size_t> perm = sorted.sort_spatially();
  ASSERT_EQ(perm.size(), before.size());
  std::vector<std::size_t> inv(perm.size());
  for (std::size_t k = 0; k < perm.size(); ++k) inv[perm[k]] = k;
  // The same grains, exactly: positions, motion, floor and pair histories. A pair whose two
  // grains swap order sees n and the relative motion reversed, so its tangential and
  // rolling springs change sign; the twisting angle (about n, of the relative spin) does not.
  for (std::size_t k = 0; k < perm.size(); ++k) {
    const std::size_t o = perm[k];
    ASSERT_EQ(sorted.unwrapped_position(k), before.unwrapped_position(o)) << k;
    ASSERT_EQ(sorted.velocity(k), before.velocity(o));
    ASSERT_EQ(sorted.spin(k), before.spin(o));
    ASSERT_EQ(sorted.radius(k), before.radius(o));
    ASSERT_EQ(std::memcmp(&sorted.contacts().floor_history[k], &before.contacts().floor_history[o], sizeof(ContactHistory)), 0);
  }
  ASSERT_EQ(sorted.contacts().touching_count(), before.contacts().touching_count());
  ASSERT_GT(before.contacts().touching_count(), 60u);
  for (std::size_t i = 0; i < before.size(); ++i)
    for (std::size_t j = i + 1; j < before.size(); ++j) {
      const ContactHistory* h = before.contacts().history(i, j);
      if (!h) continue;
      const ContactHistory* g = sorted.contacts().history(inv[i], inv[j]);
      ASSERT_NE(g, nullptr) << "pair " << i << ", " << j << " lost its contact";
      const double sign = inv[i] < inv[j] ? 1.0 : -1.0;
      for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(g->s[a], sign * h->s[a]);
        EXPECT_EQ(g->r[a], sign * h->r[a]);
      }
      EXPECT_EQ(g->q, h->q);
    }
  // Partners are near each other in memory now: random order puts them ~n/3 apart (65.2 here),
  // the 2-D Morton order of this 1.2 m column 21.9 (3.0x nearer; contact law 2).
  EXPECT_LT(mean_partner_distance(sorted), mean_partner_distance(before) / 2.5);
  // The dynamics go on as before; only the order of the force sums differs (rounding).
  before.step(50);
  sorted.step(50);
  double worst = 0;
  for (std::size_t k = 0; k < perm.size(); ++k)
    worst = std::max(worst, (sorted.unwrapped_position(k) - before.unwrapped_position(perm[k])).norm());
  EXPECT_LT(worst, 1e-12) << "m after 50 steps";
}

TEST(DemEngine, ReorderRejectsWhatIsNotAPermutation) {
  DemSystem s = falling_column(50);
  std::vector<std::size_t> bad(50, 0);
  EXPECT_THROW(s.reorder(bad), std::invalid_argument);
  EXPECT_THROW(s.reorder(std::vector<std::size_t>(49, 0)), std::invalid_argument);
}

TEST(DemEngine, BedFileErrorsAreClear) {
  DemSystem s = falling_column(50);
  const std::string path = ::testing::TempDir() + "dem_corrupt.bin";
  s.save(path);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    f.put('\x5a');
  }
  try {
    DemSystem::load(path);
    FAIL() << "corrupt file accepted";
  } catch (const DemFileError& e) {
    EXPECT_NE(std::string(e.what()).find("checksum mismatch"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
  EXPECT_THROW(DemSystem::load(path), DemFileError);  // now missing
}

// A header that claims more payload than the file holds is refused before anything is
// allocated from it (fuzz finding: a claimed 0x7e00000009 bytes asked the allocator for 138 TB).
TEST(DemEngine, BedHeaderSizeBeyondTheFileIsRefusedBeforeAllocating) {
  DemSystem s = falling_column(50);
  const std::string path = ::testing::TempDir() + "dem_huge_header.bin";
  s.save(path);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(16 + 4);  // magic, version, then the uint64 payload size
    const std::uint64_t claimed = 0x7e0000000950ull;
    f.write(reinterpret_cast<const char*>(&claimed), sizeof claimed);
  }
  try {
    DemSystem::load(path);
    FAIL() << "a header beyond the file was accepted";
  } catch (const DemFileError& e) {
    EXPECT_NE(std::string(e.what()).find("header says 138538465102160 payload bytes"), std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
}

// A bed file whose checksum is right but whose stored parameters are out of range (the fuzz
// bed harness made one in its hour on 12-21: max_overlap_fraction 0, with the CRC matched) is a
// bad file, refused as DemFileError naming the parameter; it escaped as DemParamError.
TEST(DemEngine, BedWithStoredParametersOutOfRangeIsABadFile) {
  const std::string path = std::string(TIDESURF_SOURCE_DIR) + "/tests/fuzz/corpus/bed/stored_params_invalid";
  try {
    DemSystem::load(path);
    FAIL() << "a bed with max_overlap_fraction = 0 was accepted";
  } catch (const DemFileError& e) {
    EXPECT_NE(std::string(e.what()).find("stored parameters are invalid"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("max_overlap_fraction = 0"), std::string::npos) << e.what();
  }
}

// A colliding pair drifting across x = Lx while in contact: after the wrap the contact (and
// its tangential history) is intact and the collision outcome equals the same collision far
// from the boundary (to rounding: the shifted coordinates differ by Lx in the last bits).
TEST(DemEngine, PeriodicBoundaryKeepsContacts) {
  auto run = [](double x0, bool* wrapped_during_contact) {
    DemParams p = tidesurf::dem::testing::free_space_params(0.55, 0.2);
    p.skin = 0.001;  // rebuild (and wrap) often
    const double r = 0.1;
    DemSystem s(p, {r, r}, {Vec3(x0, 2.0, 1.0), Vec3(x0 + 0.06, 2.0 + 2 * r - 1e-4, 1.0)}, 3000.0);
    // Both drift at +1 m/s in x; they approach in y and slide past each other in x.
    s.set_velocity(0, Vec3(1.0, 0.05, 0));
    s.set_velocity(1, Vec3(0.98, -0.05, 0));
    bool touched = false, wrapped = false;
    for (int k = 0; k < 200000; ++k) {
      const auto ix0 = s.particles().ix[0] + s.particles().ix[1];
      s.step();
      const ContactHistory* h = s.contacts().history(0, 1);
      if (h) {
        touched = true;
        if (s.particles().ix[0] + s.particles().ix[1] != ix0) wrapped = true;
      }
      if (touched && !h) break;
    }
    *wrapped_during_contact = wrapped;
    EXPECT_TRUE(touched);
    for (int i = 0; i < 2; ++i) {
      EXPECT_GE(s.position(i).x(), -p.skin);
      EXPECT_LT(s.position(i).x(), p.Lx + p.skin);
    }
    return std::make_pair(s.velocity(1) - s.velocity(0), s.spin(0));
  };
  bool wrapped = false, unused = false;
  // The contact lasts from t ~ 0.084 s to ~0.095 s; particle 0 drifting at 1 m/s from
  // x = 3.91 crosses the boundary x = Lx = 4 at t = 0.09 s, in the middle of it.
  const auto across = run(3.91, &wrapped);
  const auto inside = run(1.0, &unused);
  EXPECT_TRUE(wrapped) << "the contact did not span a wrap: fix the set-up";
  EXPECT_LT((across.first - inside.first).norm(), 1e-9);
  EXPECT_LT((across.second - inside.second).norm(), 1e-7);
  EXPECT_GT(inside.second.norm(), 1e-3);  // friction acted (the history mattered)
}

TEST(DemEngine, TooLargeTimestepStopsWithMessage) {
  // Two spheres stacked on the floor under gravity with dt = pi sqrt(mu/k) (N = 1):
  // omega dt > 2, leapfrog is unstable.
  DemParams p = tidesurf::dem::testing::free_space_params(0.55, 0.1);
  p.floor = true;
  p.steps_per_collision = 1.0;
  const double r = 0.1;
  DemSystem s(p, {r, r}, {Vec3(1, 1, r - 1e-5), Vec3(1, 1, 3 * r - 2e-5)}, 3000.0);
  s.set_acceleration([](double) { return Vec3(0, 0, -1.0); });
  try {
    s.step(100000);
    FAIL() << "unstable run was not stopped";
  } catch (const DemStabilityError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("smaller dt"), std::string::npos) << m;
    EXPECT_TRUE(m.find("energy growth") != std::string::npos ||
                m.find("overlap limit") != std::string::npos) << m;
  }
  // With the overlap stop out of the way the energy check catches it.
  p.overlap_stop_fraction = 1e9;
  DemSystem e(p, {r, r}, {Vec3(1, 1, r - 1e-5), Vec3(1, 1, 3 * r - 2e-5)}, 3000.0);
  e.set_acceleration([](double) { return Vec3(0, 0, -1.0); });
  try {
    e.step(100000);
    FAIL() << "energy growth not detected";
  } catch (const DemStabilityError& err) {
    const std::string m = err.what();
    EXPECT_NE(m.find("DEM energy growth detected"), std::string::npos) << m;
    EXPECT_NE(m.find("use a smaller dt"), std::string::npos) << m;
  }
}

TEST(DemEngine, OverlapStopNamesTheContact) {
  // Impact at 20x the expected speed: overlap ~20% of R, far beyond the 5% stop.
  DemParams p = tidesurf::dem::testing::free_space_params(0.55, 0.01);
  DemSystem s(p, {0.1, 0.1}, {Vec3(1, 2, 1), Vec3(1.2001, 2, 1)}, 3000.0);
  s.set_velocity(0, Vec3(0.1, 0, 0));
  s.set_velocity(1, Vec3(-0.1, 0, 0));
  try {
    s.step(100000);
    FAIL() << "overlap not detected";
  } catch (const DemStabilityError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("overlap of particles 0 and 1"), std::string::npos) << m;
    EXPECT_NE(m.find("increase k_n"), std::string::npos) << m;
  }
}

TEST(DemEngine, LoftedParticlesAreCounted) {
  DemParams p = tidesurf::dem::testing::free_space_params(0.55, 0.1);
  p.floor = true;
  p.ceiling = 2.0;
  DemSystem s(p, {0.1, 0.1}, {Vec3(1, 1, 0.1), Vec3(2, 2, 0.1)}, 3000.0);
  s.set_velocity(0, Vec3(0, 0, 1.0));
  s.advance_to(3.0);
  EXPECT_EQ(s.particles().lofted_count(), 1u);
  EXPECT_TRUE(s.particles().lofted[0]);
  EXPECT_GT(s.position(0).z(), 2.0);
  EXPECT_EQ(s.velocity(0).norm(), 0.0);  // frozen, not lost
  EXPECT_FALSE(s.particles().lofted[1]);
}
