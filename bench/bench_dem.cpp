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

#include "components/dem/bed_builder.hpp"
#include "components/dem/dem_system.hpp"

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
  state.counters["contacts"] = static_cast<double>(s.contact_count());
  state.counters["floor_contacts"] = static_cast<double>(s.floor_contact_count());
  state.counters["verlet_pairs"] = static_cast<double>(s.pair_list_size());
  state.counters["dt_s"] = s.dt();
}
BENCHMARK(BM_DemStep)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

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
