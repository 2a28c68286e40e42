// The work-skipping shortcuts of the engine: the quiescent skip (jump the clock while the bed
// is at rest and the drive has barely changed) and the frozen substrate. Both must leave the
// physics that matters unchanged: when a grain starts to move, and where it ends.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "components/dem/engine/dem_system.hpp"
#include "dem_test_util.hpp"
#include "framework/angles.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

namespace {
constexpr double kR = 0.1;     // m
constexpr double kG = 1.0;     // m/s^2
constexpr double kRho = 3000;  // kg/m^3
constexpr double kDeg = deg_to_rad(1.0);  // radians per degree (kept a factor: the tests' inputs are unchanged)

DemParams floor_params() {
  DemParams p = tidesurf::dem::testing::free_space_params(0.55, 0.1);
  p.floor = true;
  return p;
}

/// One sphere on the floor, g = kG tilting towards +x at a constant rate from 0 to theta_max
/// over `ramp` s, then held. The rolling cap holds it up to tan(theta) = mu_r beta
/// (test_friction.cpp derives it), so it starts to roll at t = ramp theta_c / theta_max.
DemSystem tilting_sphere(double theta_max, double ramp) {
  const DemParams p = floor_params();
  DemSystem probe(p, {kR}, {Vec3(1, 1, kR)}, kRho);
  const double x0 = probe.mass(0) * kG / probe.k_n();
  DemSystem s(p, {kR}, {Vec3(1, 1, kR - x0)}, kRho);
  s.set_acceleration([theta_max, ramp](double t) {
    const double a = theta_max * std::min(1.0, t / ramp);
    return Vec3(kG * std::sin(a), 0.0, -kG * std::cos(a));
  });
  return s;
}

/// First time (s, at `chunk` resolution) the sphere has moved more than `d` since t = 0.
double onset_time(DemSystem& s, double t_end, double chunk, double d) {
  while (s.time() < t_end) {
    s.advance_to(s.time() + chunk);
    if (s.displacement(0).norm() > d) return s.time();
  }
  return -1;
}

QuiescentSkip skip(double wake) {
  QuiescentSkip q;
  q.wake_change = wake;
  q.rest_speed = 1e-4;
  q.rest_acceleration = wake / 10;
  q.check_interval = 50;
  q.scan_step = 0.01;
  return q;
}
}  // namespace

// The onset of rolling under a slowly rising slope is the event the patches are about. With
// the skip, the drive reaches the sphere in steps of wake_change |g| (1e-3 rad of tilt), so
// the onset may come late by the time the tilt takes to turn that much, plus a check interval
// and the detection chunk; the full run is the reference. The ramp is slow against the
// sphere's ringing after each step (~0.2 s), as the 4 h tilt of a patch is, so that most of
// the wait is skipped: the test asserts it.
TEST(DemShortcuts, QuiescentSkipKeepsTheRollingOnsetAndSkipsTheWait) {
  const double theta_c = std::atan(floor_params().mu_r * floor_params().beta);
  const double theta_max = theta_c + 3 * kDeg, ramp = 300.0, chunk = 0.5;
  const double t_expected = ramp * theta_c / theta_max;

  DemSystem full = tilting_sphere(theta_max, ramp);
  const double t_full = onset_time(full, ramp + 10, chunk, 2e-3);

  DemSystem fast = tilting_sphere(theta_max, ramp);
  fast.set_quiescent_skip(skip(1e-3));
  const double t_fast = onset_time(fast, ramp + 10, chunk, 2e-3);

  // The reference rolls where the statics say (2 mm of roll-out at a = (5/7) g (sin - mu_r
  // beta cos) ~ 0.02 m/s^2 just past theta_c takes ~1 s; the slope keeps rising).
  ASSERT_GT(t_full, 0);
  EXPECT_NEAR(t_full, t_expected, 2.0);
  // 1e-3 rad of tilt takes 1e-3 ramp / theta_max = 0.44 s; plus 50 steps and a chunk.
  const double lag = 1e-3 * ramp / theta_max + 50 * fast.dt() + chunk;
  ASSERT_GT(t_fast, 0);
  EXPECT_NEAR(t_fast, t_full, lag);
  // ... while most of the held phase was skipped, not integrated.
  EXPECT_GT(fast.quiescent_skip().skipped_time, 0.5 * t_expected);
  EXPECT_LT(fast.steps_taken(), full.steps_taken() / 2);
}

// The skip decides from the state and the step count only: a run saved and resumed mid-way
// ends bitwise identical to an uninterrupted one, skipped time included.
TEST(DemShortcuts, QuiescentSkipResumesBitIdentically) {
  const double theta_max = 30 * kDeg, ramp = 60.0;  // held throughout: mostly skipped
  DemSystem straight = tilting_sphere(theta_max, ramp);
  straight.set_quiescent_skip(skip(1e-3));
  straight.advance_to(40.0);

  DemSystem first = tilting_sphere(theta_max, ramp);
  first.set_quiescent_skip(skip(1e-3));
  first.advance_to(17.3);
  const std::string path = ::testing::TempDir() + "dem_skip_resume.bin";
  first.save(path);
  DemSystem resumed = DemSystem::load(path);
  resumed.set_acceleration([theta_max, ramp](double t) {
    const double a = theta_max * std::min(1.0, t / ramp);
    return Vec3(kG * std::sin(a), 0.0, -kG * std::cos(a));
  });
  resumed.set_quiescent_skip(skip(1e-3));
  resumed.advance_to(40.0);
  std::remove(path.c_str());

  ASSERT_GT(straight.quiescent_skip().skipped_time, 10.0);
  EXPECT_EQ(straight.time(), resumed.time());
  EXPECT_EQ(straight.steps_taken(), resumed.steps_taken());
  EXPECT_EQ(straight.quiescent_skip().skipped_time, resumed.quiescent_skip().skipped_time);
  const Vec3 a = straight.position(0), b = resumed.position(0);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * 3), 0);
  const ContactHistory& h = straight.contacts().floor_history[0];
  const ContactHistory& g = resumed.contacts().floor_history[0];
  EXPECT_EQ(std::memcmp(&h, &g, sizeof h), 0);
}

// A bed at rest under a constant drive is skipped to the end in a few jumps (each at most
// skip_displacement / its residual speed long); one that is still moving is integrated.
TEST(DemShortcuts, RestIsTestedOnTheState) {
  DemSystem s = tilting_sphere(10 * kDeg, 1e-9);  // constant tilted field from the start
  s.set_quiescent_skip(skip(1e-3));
  s.set_velocity(0, Vec3(0.01, 0, 0));  // moving: must be integrated
  EXPECT_FALSE(s.quiescent_skip().rests(s.rest_state()));
  s.advance_to(2.0);                    // friction stops it and it comes to rest
  EXPECT_TRUE(s.quiescent_skip().rests(s.rest_state()));
  const auto steps = s.steps_taken();
  s.advance_to(1000.0);
  EXPECT_EQ(s.time(), 1000.0);
  // Integrating would take 998 s / dt = 1.3e6 steps; the residual ringing (~1e-6 m/s) allows
  // jumps of ~100 s, each followed by a 50-step check interval.
  EXPECT_LT(s.steps_taken() - steps, 0.01 * 998.0 / s.dt());
  EXPECT_GT(s.quiescent_skip().skipped_time, 990.0);
}

TEST(DemShortcuts, InconsistentSkipOptionsAreRefused) {
  DemSystem s = tilting_sphere(10 * kDeg, 1.0);
  QuiescentSkip q = skip(1e-3);
  q.rest_acceleration = 1e-3;  // = wake_change: a jump could leave the bed "at rest"
  try {
    s.set_quiescent_skip(q);
    FAIL() << "accepted rest_acceleration = wake_change";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at most half of wake_change"), std::string::npos) << e.what();
  }
  q = skip(1e-3);
  q.check_interval = 0;
  EXPECT_THROW(s.set_quiescent_skip(q), std::invalid_argument);
  q = skip(0);  // off: other fields are not checked
  q.check_interval = 0;
  EXPECT_NO_THROW(s.set_quiescent_skip(q));
}

// Frozen substrate: a settled column with its lower part frozen. Frozen grains never move,
// still carry the grains above (nothing sinks through them), and their mutual pairs leave
// the neighbour list; the flags survive a checkpoint.
TEST(DemShortcuts, FrozenSubstrateHoldsStillAndCarriesTheGrainsAbove) {
  DemSystem s = tidesurf::dem::testing::random_column(150, 3, 0.5);
  s.set_acceleration([](double) { return Vec3(0, 0, -2.0); });
  s.advance_to(4.0);  // fallen and mostly settled
  const std::size_t pairs_before = s.contacts().pairs.size();
  const std::size_t nf = s.freeze_below(0.15);
  ASSERT_GT(nf, 20u);
  ASSERT_LT(nf, s.size() - 20);
  EXPECT_EQ(s.particles().frozen_count(), nf);
  EXPECT_LT(s.contacts().pairs.size(), pairs_before);
  std::vector<Vec3> frozen_at(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) frozen_at[i] = s.position(i);

  // Shake the free grains with a sideways field; the frozen ones must not move at all.
  s.set_acceleration([](double t) { return Vec3(0.8 * std::sin(3 * t), 0, -2.0); });
  s.advance_to(7.0);
  double lowest_free = 1e9;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.particles().frozen[i]) {
      EXPECT_EQ(s.position(i), frozen_at[i]) << "frozen grain " << i << " moved";
      EXPECT_EQ(s.velocity(i).norm(), 0.0);
    } else {
      lowest_free = std::min(lowest_free, s.position(i).z() - s.radius(i));
    }
  }
  EXPECT_GT(lowest_free, 0.05);  // supported by the frozen layer, not fallen to the floor

  const std::string path = ::testing::TempDir() + "dem_frozen.bin";
  s.save(path);
  DemSystem back = DemSystem::load(path);
  std::remove(path.c_str());
  EXPECT_EQ(back.particles().frozen_count(), nf);
}

// ---- active set (island sleeping) ----
namespace {
ActiveSet sleeping(double speed, double rest_acc, double wake_acc, long checks = 3, long interval = 10) {
  ActiveSet a;
  a.sleep_speed = speed;
  a.sleep_acceleration = rest_acc;
  a.wake_acceleration = wake_acc;
  a.sleep_checks = checks;
  a.check_interval = interval;
  return a;
}

DemSystem settled_column(const std::string& name) {
  DemSystem s = tidesurf::dem::testing::random_column(150, 3, 0.5);
  s.set_acceleration([](double) { return Vec3(0, 0, -2.0); });
  s.advance_to(4.0);  // fallen and mostly settled (as in the frozen-substrate test)
  const std::string path = ::testing::TempDir() + name;
  s.save(path);
  DemSystem back = DemSystem::load(path);
  std::remove(path.c_str());
  back.set_acceleration([](double) { return Vec3(0, 0, -2.0); });
  return back;
}

double max_distance(const DemSystem& a, const DemSystem& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a.position(i) - b.position(i)).norm());
  return d;
}
}  // namespace

// A settled column under a constant drive falls asleep grain by grain and stays where the full
// computation keeps it; the saving is counted.
TEST(ActiveSet, ARestingColumnFallsAsleepAndStaysWhereTheFullRunKeepsIt) {
  DemSystem full = settled_column("active_rest_a.bin");
  DemSystem fast = settled_column("active_rest_b.bin");
  fast.set_active_set(sleeping(2e-3, 2e-2, 2e-1));
  full.advance_to(8.0);
  fast.advance_to(8.0);
  const double steps = static_cast<double>(fast.steps_taken());
  const double slept = static_cast<double>(fast.active_set().slept_grain_steps);
  std::printf("asleep at the end %zu of %zu; grain-steps slept %.0f of %.0f (%.0f %%); largest position "
              "difference from the full run %.3g m\n",
              fast.active_set().asleep_count(), fast.size(), slept, 150.0 * (steps - 4.0 / fast.dt()),
              100.0 * slept / (150.0 * (8.0 - 4.0) / fast.dt()), max_distance(full, fast));
  EXPECT_GT(fast.active_set().asleep_count(), fast.size() / 2);
  EXPECT_GT(slept, 0.3 * 150.0 * (8.0 - 4.0) / fast.dt());
  EXPECT_LT(max_distance(full, fast), 2e-3);  // 4 % of the smallest radius (0.05 m)
}

// A sleeper hit by a moving grain wakes at the first touching step and takes the impulse: it
// wakes with the force of that state and the step's second half kick, so how far it is pushed
// is the full run's to 0.1 % (contact law 2: 1.140 against 1.141 mm measured; law 1: 1.133
// against 1.134 mm, and 1.116 mm when a woken grain kept the force it fell asleep with and
// missed that half kick).
TEST(ActiveSet, ASleeperHitByAMovingGrainWakesAndTakesTheImpulse) {
  const DemParams p = floor_params();
  auto pair_on_floor = [&]() {
    DemSystem probe(p, {kR}, {Vec3(1, 1, kR)}, kRho);
    const double x0 = probe.mass(0) * kG / probe.k_n();
    DemSystem s(p, {kR, kR}, {Vec3(1.0, 1, kR - x0), Vec3(1.0 + 2 * kR + 0.002, 1, kR - x0)}, kRho);
    s.set_acceleration([](double) { return Vec3(0, 0, -kG); });
    s.advance_to(1.0);  // both at rest on the floor
    return s;
  };
  DemSystem full = pair_on_floor(), fast = pair_on_floor();
  fast.set_active_set(sleeping(1e-3, 1e-2, 1e-1, 3, 10));
  fast.advance_to(1.5);
  ASSERT_TRUE(fast.active_set().is_asleep(0));
  // 2 mm apart: the rolling resistance (mu_r beta g ~ 0.7 m/s^2) stops the mover in ~7 mm.
  for (DemSystem* s : {&full, &fast}) s->set_velocity(1, Vec3(-0.1, 0, 0));
  bool woke = false;
  for (int k = 0; k < 200; ++k) {  // 20 s: the mover rolls into the sleeper
    full.advance_to(full.time() + 0.1);
    fast.advance_to(fast.time() + 0.1);
    woke = woke || (!fast.active_set().is_asleep(0) && fast.velocity(0).norm() > 1e-3);
  }
  EXPECT_TRUE(woke) << "the hit grain never woke and moved";
  const double vf = full.unwrapped_position(0).x() - 1.0, va = fast.unwrapped_position(0).x() - 1.0;
  std::printf("hit grain's travel: full %.4g m, active set %.4g m\n", vf, va);
  ASSERT_LT(vf, -5e-4) << "the full run's grain moved (the test needs a collision)";
  EXPECT_NEAR(va, vf, 0.01 * std::fabs(vf));
}

// Under a slowly rising slope a sleeping sphere wakes when the drive leaves its balance and
// starts to roll at the rolling-cap angle, late by at most the time the tilt takes to turn
// wake_acceleration rad plus the check delays.
TEST(ActiveSet, TheDriveWakesASleeperAndTheRollingOnsetIsKept) {
  const double theta_c = std::atan(floor_params().mu_r * floor_params().beta);
  const double theta_max = theta_c + 3 * kDeg, ramp = 300.0, chunk = 0.5;
  DemSystem full = tilting_sphere(theta_max, ramp);
  const double t_full = onset_time(full, ramp + 10, chunk, 2e-3);
  DemSystem fast = tilting_sphere(theta_max, ramp);
  const ActiveSet a = sleeping(1e-4, 1e-4, 1e-3, 3, 50);
  fast.set_active_set(a);
  const double t_fast = onset_time(fast, ramp + 10, chunk, 2e-3);
  const double lag = ramp / theta_max * a.wake_acceleration + 2 * chunk +
                     a.check_interval * a.sleep_checks * fast.dt();
  std::printf("rolling onset: full %.2f s, active set %.2f s (allowed lag %.2f s); grain-steps slept %lld of %lld\n",
              t_full, t_fast, lag, static_cast<long long>(fast.active_set().slept_grain_steps),
              static_cast<long long>(fast.steps_taken()));
  ASSERT_GT(t_full, 0);
  EXPECT_GE(t_fast, t_full - chunk);
  EXPECT_LE(t_fast, t_full + lag);
  // Each wake (every 1e-3 rad of tilt, ~0.4 s here) costs the rest and sleep checks (150 steps)
  // and the ringing of the step: about half the steps are slept (0.48 measured).
  EXPECT_GT(fast.active_set().slept_grain_steps, fast.steps_taken() / 3) << "the sphere slept through much of the wait";
}

// Sleep-wake cycles keep the energy account: the drive turns by 4 deg every 1.5 s (every
// sleeper wakes at the turn and most fall asleep again before the next), and the engine's
// growth E_mech - E_ref - W_ext stays within the integrator's fluctuation, as in the full run.
// A woken grain that started from a force it kept while asleep would gain or lose the
// difference in its first half kick.
TEST(ActiveSet, SleepWakeCyclesKeepTheEnergyAccount) {
  auto rocking = [](double t) {  // 0, 4, 8, 4, 0, 4, ... deg, held 1.5 s each
    const int k = static_cast<int>(t / 1.5) % 4;
    const double a = (k == 3 ? 1 : k) * 4.0 * kDeg;
    return Vec3(2.0 * std::sin(a), 0.0, -2.0 * std::cos(a));
  };
  DemSystem full = settled_column("active_energy_a.bin");
  DemSystem fast = settled_column("active_energy_b.bin");
  fast.set_active_set(sleeping(2e-3, 2e-2, 5e-2));  // a turn of 4 deg is 0.07 |g| of imbalance
  double worst_full = 0, worst_fast = 0;
  std::size_t wakes = 0, peak_asleep = 0;
  std::vector<bool> was(fast.size(), false);
  for (DemSystem* s : {&full, &fast}) s->set_acceleration(rocking);
  fast.advance_to(4.0);
  const double scale_at_start = fast.energy_account().scale();
  for (double t = 4.05; t < 16.0; t += 0.05) {
    full.advance_to(t);
    fast.advance_to(t);
    worst_full = std::max(worst_full, full.energy_growth() / full.energy_account().scale());
    worst_fast = std::max(worst_fast, fast.energy_growth() / fast.energy_account().scale());
    for (std::size_t i = 0; i < fast.size(); ++i) {
      wakes += was[i] && !fast.active_set().is_asleep(i);
      was[i] = fast.active_set().is_asleep(i);
    }
    peak_asleep = std::max(peak_asleep, fast.active_set().asleep_count());
  }
  std::printf("largest energy growth / scale: full run %.3g, active set %.3g; %zu wakes seen, up to %zu of %zu asleep\n",
              worst_full, worst_fast, wakes, peak_asleep, fast.size());
  ASSERT_GT(peak_asleep, fast.size() / 2) << "the cycles need sleepers";
  ASSERT_GT(wakes, fast.size()) << "the cycles need wakes";
  EXPECT_LT(worst_fast, std::max(2.0 * worst_full, 0.01));
  // The engine's tally sees every wake (the samples above see those that outlast 0.05 s), and
  // a grain wakes only after it slept.
  const auto& y = fast.active_set().tally;
  EXPECT_GE(y.touch_wakes + y.drive_wakes, static_cast<std::int64_t>(wakes));
  EXPECT_GE(y.sleeps, y.touch_wakes + y.drive_wakes);
  EXPECT_GT(y.slept_kinetic_energy, 0.0);
  // The sleeps did not restart the account: its scale only grows (a restart resets it).
  EXPECT_GE(fast.energy_account().scale(), scale_at_start);
  EXPECT_GT(y.wake_kick_energy, 0.0);
  EXPECT_EQ(full.active_set().tally.sleeps, 0);
}

TEST(ActiveSet, ResumesBitIdenticallyAndDoesNotDependOnTheThreadCount) {
  const ActiveSet a = sleeping(2e-3, 2e-2, 2e-1);
  DemSystem straight = settled_column("active_resume_a.bin");
  straight.set_active_set(a);
  straight.advance_to(6.0);
  DemSystem first = settled_column("active_resume_b.bin");
  first.set_active_set(a);
  first.set_threads(2);
  first.advance_to(5.1);
  const std::string path = ::testing::TempDir() + "active_resume.bin";
  first.save(path);
  DemSystem resumed = DemSystem::load(path);
  std::remove(path.c_str());
  resumed.set_acceleration([](double) { return Vec3(0, 0, -2.0); });
  resumed.set_active_set(a);
  resumed.advance_to(6.0);
  ASSERT_GT(straight.active_set().asleep_count(), 0u);
  EXPECT_EQ(straight.active_set().asleep_count(), resumed.active_set().asleep_count());
  EXPECT_EQ(straight.active_set().slept_grain_steps, resumed.active_set().slept_grain_steps);
  EXPECT_EQ(straight.steps_taken(), resumed.steps_taken());
  for (std::size_t i = 0; i < straight.size(); ++i) {
    const Vec3 x = straight.position(i), y = resumed.position(i);
    ASSERT_EQ(std::memcmp(x.data(), y.data(), sizeof(double) * 3), 0) << "grain " << i;
  }
}

TEST(ActiveSet, InconsistentOptionsAreRefused) {
  DemSystem s = tilting_sphere(10 * kDeg, 1.0);
  try {
    s.set_active_set(sleeping(1e-3, 1e-2, 1e-2));
    FAIL() << "accepted wake_acceleration = sleep_acceleration";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("must exceed sleep_acceleration"), std::string::npos) << e.what();
  }
  EXPECT_THROW(s.set_active_set(sleeping(1e-3, 1e-2, 1e-1, 0)), std::invalid_argument);
  EXPECT_THROW(s.set_active_set(sleeping(1e-3, 1e-2, 1e-1, 3, 0)), std::invalid_argument);
  EXPECT_NO_THROW(s.set_active_set(sleeping(0, 0, 0, 0, 0)));  // off: other fields are not checked
}
