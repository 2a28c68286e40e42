// DEM throughput: particle-steps per second on a settled seed-size bed (7141 spheres, 8 x 8 m,
// full contact model: normal + tangential + rolling + twisting), 1 and 2 threads.
//
// The bed is read from $TIDESURF_DEM_BED, else <source>/build/dem_bench_bed.bin; if that file
// does not exist it is built once with build_bed (seed 1; takes tens of minutes) and saved.
// Also the cost of one self-gravity evaluation (slab, direct) on that bed.
// Run:  build/<dir>/bench/bench_dem --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>

#include "components/dem/patch/bed_builder.hpp"
#include "components/dem/engine/dem_system.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

namespace {
std::string bed_path() {
  if (const char* e = std::getenv("TIDESURF_DEM_BED")) return e;
  return std::string(TIDESURF_SOURCE_DIR) + "/build/dem_bench_bed.bin";
}

const DemSystem& settled_bed() {
  static std::unique_ptr<DemSystem> bed;
  if (!bed) {
    const std::string path = bed_path();
    if (std::ifstream(path).good()) {
      bed = std::make_unique<DemSystem>(DemSystem::load(path));
    } else {
      std::cerr << "bench_dem: building the 7141-sphere bed (once) into " << path << "\n";
      BedReport rep;
      bed = std::make_unique<DemSystem>(build_bed(DemParams{}, BedSpec{}, 1, &rep));
      bed->save(path);
    }
  }
  return *bed;
}

void BM_DemStep(benchmark::State& state) {
  DemSystem s = settled_bed();
  s.set_acceleration([](double) { return Vec3(0, 0, -1e-4); });
  s.set_threads(static_cast<int>(state.range(0)));
  const long steps = 50;
  for (auto _ : state) s.step(steps);
  state.counters["particle_steps_per_s"] = benchmark::Counter(
      static_cast<double>(s.size() * steps), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["particles"] = static_cast<double>(s.size());
  state.counters["contacts"] = static_cast<double>(s.contacts().touching_count());
  state.counters["floor_contacts"] = static_cast<double>(s.contacts().floor_count());
  state.counters["verlet_pairs"] = static_cast<double>(s.contacts().pairs.size());
  state.counters["dt_s"] = s.dt();
}
BENCHMARK(BM_DemStep)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

// The same bed with the active set on (island sleeping, DemSystem::set_active_set): after
// 3000 steps to let the resting grains fall asleep, the rate counts every particle (awake or
// asleep) as BM_DemStep does, so the ratio of the two is the saving on a bed at rest; the
// counter asleep_fraction says how much of the bed slept. Limits: sleep below 1e-5 m/s and
// 1e-2 |g| of imbalance, wake above 1e-1 |g| (not yet validated on beds that move grains).
void BM_DemStepActiveSet(benchmark::State& state) {
  DemSystem s = settled_bed();
  s.set_acceleration([](double) { return Vec3(0, 0, -1e-4); });
  s.set_threads(static_cast<int>(state.range(0)));
  ActiveSet a;
  a.sleep_speed = 1e-5;
  a.sleep_acceleration = 1e-2;
  a.wake_acceleration = 1e-1;
  s.set_active_set(a);
  s.step(3000);
  const long steps = 50;
  for (auto _ : state) s.step(steps);
  state.counters["particle_steps_per_s"] = benchmark::Counter(
      static_cast<double>(s.size() * steps), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["asleep_fraction"] = static_cast<double>(s.active_set().asleep_count()) / static_cast<double>(s.size());
}
BENCHMARK(BM_DemStepActiveSet)->Arg(1)->UseRealTime()->Unit(benchmark::kMillisecond);

// One evaluation of the optional patch self-gravity field on the same bed (docs/dem.md
// "Patch self-gravity"): range(0) = mode (1 slab, 2 direct), range(1) = threads.
void BM_SelfGravity(benchmark::State& state) {
  const Particles& p = settled_bed().particles();
  SelfGravityOptions o;
  o.mode = state.range(0) == 1 ? SelfGravityMode::slab : SelfGravityMode::direct;
  std::vector<double> ax, ay, az;
  const double L = settled_bed().params().Lx;
  for (auto _ : state) self_gravity_acceleration(p, L, L, o, ax, ay, az, static_cast<int>(state.range(1)));
  state.counters["particles"] = static_cast<double>(p.size());
}
BENCHMARK(BM_SelfGravity)->Args({1, 1})->Args({2, 1})->Args({2, 2})->UseRealTime()->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
