// Automatic thread count (ThreadTuner): with a fake clock whose cost per step depends on the
// thread count, the tuner must settle on the faster count, leave a count that became slow
// quickly, return when it is fast again, and spend little time probing the slow one. In a
// DemSystem it must change nothing but the speed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "components/dem/engine/dem_system.hpp"
#include "components/dem/engine/thread_tuner.hpp"
#include "dem_test_util.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

namespace {
/// Drives a tuner for `seconds` of fake wall time, each step costing cost(threads).
/// Returns the fraction of the time spent on two threads.
template <class Cost>
double drive(ThreadTuner& t, double& clock, double seconds, Cost cost) {
  const double end = clock + seconds;
  double on_two = 0;
  while (clock < end) {
    const double c = cost(t.threads());
    if (t.threads() == 2) on_two += c;
    clock += c;
    t.step_done();
  }
  return on_two / seconds;
}
}  // namespace

TEST(ThreadTuner, KeepsTwoThreadsOnAnIdleMachine) {
  double clock = 0;
  ThreadTuner t(2, [&clock] { return clock; });
  EXPECT_EQ(t.threads(), 2);  // starts with all threads
  // Idle machine: 1 ms per step on one thread, 0.58 ms on two (the measured 1.72x).
  const double two = drive(t, clock, 600.0, [](int n) { return n == 1 ? 1e-3 : 0.58e-3; });
  EXPECT_EQ(t.threads(), 2);
  // Probes of one thread (32 steps every 10-160 s) take well under 1 % of the time.
  EXPECT_GT(two, 0.99);
  EXPECT_NEAR(t.seconds_per_step(1), 1e-3, 1e-9);
  EXPECT_NEAR(t.seconds_per_step(2), 0.58e-3, 1e-9);
}

TEST(ThreadTuner, DropsToOneThreadWhenACoreIsBusyAndComesBack) {
  double clock = 0;
  ThreadTuner t(2, [&clock] { return clock; });
  // Another job holds a core: two threads 30x slower than one (measured 0.35 M against 10 M
  // particle-steps/s). The first probe comes 2 s in: the tuner must be on one thread then.
  drive(t, clock, 3.0, [](int n) { return n == 1 ? 1e-3 : 30e-3; });
  EXPECT_EQ(t.threads(), 1);
  // Staying busy for an hour: the slow count is probed less and less often (every 160 s at
  // most, each probe cut short at twice the fast count's time), so it costs under 1 %.
  const double two = drive(t, clock, 3600.0, [](int n) { return n == 1 ? 1e-3 : 30e-3; });
  EXPECT_EQ(t.threads(), 1);
  EXPECT_LT(two, 0.01);
  // The other job ends: back on two threads within one probe interval (at most 160 s).
  drive(t, clock, 170.0, [](int n) { return n == 1 ? 1e-3 : 0.58e-3; });
  EXPECT_EQ(t.threads(), 2);
}

TEST(ThreadTuner, IgnoresDifferencesWithinTheNoise) {
  double clock = 0;
  ThreadTuner t(2, [&clock] { return clock; });
  // One thread 3 % faster: below the 5 % needed to switch, so no flip-flopping.
  drive(t, clock, 600.0, [](int n) { return n == 1 ? 0.97e-3 : 1e-3; });
  EXPECT_EQ(t.threads(), 2);
}

TEST(ThreadTuner, OneThreadAvailableMeansOneThread) {
  ThreadTuner t(1);
  EXPECT_EQ(t.threads(), 1);
  for (int k = 0; k < 100; ++k) t.step_done();
  EXPECT_EQ(t.threads(), 1);
}

// In the engine the tuner changes the thread count during the run and nothing else: a run in
// automatic mode on a "busy" machine drops to one thread and ends bit for bit where a run on
// one thread ends.
TEST(ThreadTuner, AutomaticThreadsChangeNothingButTheSpeed) {
  DemSystem fixed = tidesurf::dem::testing::random_column(2100, 3, 1.0);
  for (std::size_t i = 0; i < fixed.size(); ++i)  // stirred, so that grains collide at once
    fixed.set_velocity(i, 0.3 * Vec3(std::sin(1.3 * i), std::cos(2.1 * i), std::sin(0.7 * i + 1)));
  fixed.set_acceleration([](double) { return Vec3(0.1, 0.0, -2.0); });
  DemSystem automatic = fixed;
  fixed.set_threads(1);
  double clock = 0;
  automatic.set_threads(0);
  automatic.set_thread_tuner(ThreadTuner(2, [&clock] { return clock; }));
  ASSERT_EQ(automatic.threads_in_use(), 2);
  int used_two = 0;
  for (int k = 0; k < 600; ++k) {
    if (automatic.threads_in_use() == 2) ++used_two;
    clock += automatic.threads_in_use() == 1 ? 0.01 : 0.3;  // two threads 30x slower
    automatic.step();
    fixed.step();
  }
  EXPECT_EQ(automatic.threads_in_use(), 1);
  EXPECT_GT(used_two, 0);
  const Particles& a = automatic.particles();
  const Particles& b = fixed.particles();
  ASSERT_GT(fixed.contacts().touching_count(), 10u);  // the steps exercised contacts (25 here)
  EXPECT_EQ(std::memcmp(a.x.data(), b.x.data(), a.x.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.vz.data(), b.vz.data(), a.vz.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.wy.data(), b.wy.data(), a.wy.size() * sizeof(double)), 0);
}
