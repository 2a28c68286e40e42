// The cost estimate of a response table (study_cost.hpp): a hand-computed case (time step,
// stage steps, bed build, core-seconds, pilot range, tilted beds, wall on K cores), the time
// step of both contact laws against the engine's own DemSystem, and the counted steps against
// a real (tiny) patch run to the end. Times are never measured here.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "components/dem/patch/bed_builder.hpp"
#include "components/dem/patch_component.hpp"
#include "components/resurfacing/resurfacing_study_component.hpp"
#include "components/resurfacing/study_cost.hpp"
#include "framework/angles.hpp"
#include "framework/units.hpp"
#include "framework/work_units.hpp"

using namespace tidesurf;
namespace fs = std::filesystem;

namespace {

// 1000 grains of one size, 1 kg each (r = 0.1 m), k_n = 50 N/m given, 30 steps per collision:
// dt = (pi/30) sqrt(mu_min/k_n) = (pi/30) sqrt(0.5/50) = 0.0104720 s.
dem::PatchProtocol hand_protocol() {
  dem::PatchProtocol P;
  P.bed.count = 1000;
  P.bed.r_min = P.bed.r_max = 0.1;
  P.bed.grain_density = 1.0 / (4.0 / 3.0 * M_PI * 1e-3);
  P.bed.stage_gravity = {1e-2, 1e-4};
  P.params.Lx = P.params.Ly = 2.0;
  P.params.contact_law = dem::ContactLaw::constant_stiffness;  // k_n as given for every pair
  P.params.k_n = 50;
  P.params.steps_per_collision = 30;
  P.tilt_time = 100;
  P.settle_time = 50;
  return P;
}

EngineRate hand_rate() {
  EngineRate r;
  r.particle_step_s = 1e-7;
  r.step_s = 1e-5;  // a step of 1000 grains: 1e-5 + 1000 x 1e-7 = 1.1e-4 s
  return r;
}

}  // namespace

TEST(StudyCost, HandComputedPatch) {
  const PatchCost c = estimate_patch_cost(hand_protocol(), 200.0, hand_rate());
  EXPECT_NEAR(c.dt_s, M_PI / 30 * 0.1, 1e-15);
  // tilt ceil(100 / 0.0104720) = ceil(9549.30) = 9550; the settle ends at 150 s on the same
  // clock: ceil(14323.94) - 9550 = 4774; the encounter ceil(200 / dt) = ceil(19098.59) = 19099.
  EXPECT_EQ(c.tilt.steps, 9550);
  EXPECT_EQ(c.settle.steps, 4774);
  EXPECT_EQ(c.encounter.steps, 19099);
  EXPECT_EQ(c.patch_steps(), 33423);
  EXPECT_NEAR(c.patch_core_s(), 33423 * 1.1e-4, 1e-9);           // 3.67653 s
  EXPECT_NEAR(c.encounter_core_s(), 19099 * 1.1e-4, 1e-9);
  EXPECT_NEAR(c.rate.particle_steps_per_s(1000), 1000 / 1.1e-4, 1e-3);
  // Bed build, first stage at the building stiffness for the fall from the column top:
  // H = 1000 x 4.18879e-3 m^3 / (2 x 2 m^2 x 0.3) + 2 x 0.1 m = 3.69066 m,
  // v = sqrt(2 x 0.01 x H) = 0.271686 m/s, k = m v^2 / (0.02 R)^2 = 18453.3 N/m,
  // dt_b = (pi/30) sqrt(0.5 / k) = 5.45101e-4 s; the second stage at the softer final contact.
  ASSERT_TRUE(c.bed_estimated);
  ASSERT_EQ(c.bed_min.size(), 2u);
  EXPECT_NEAR(c.bed_min[0].dt_s, 5.45101e-4, 1e-9);
  EXPECT_NEAR(c.bed_min[1].dt_s, c.dt_s, 1e-15);
  // Shortest: 2 s each (stage_min_time): ceil(2 / dt_b) = 3670, ceil(2 / dt) = 191. Longest:
  // 60 s (stage_max_time) then 300 s (last_stage_max_time): 110072 + 28648.
  EXPECT_EQ(c.bed_steps(false), 3670 + 191);
  EXPECT_EQ(c.bed_steps(true), 110072 + 28648);
  EXPECT_FALSE(c.quiescent_skip);
}

TEST(StudyCost, HandComputedTable) {
  dem::PatchProtocol P = hand_protocol();
  TablePlan plan;
  plan.budget = 10;
  plan.pilot_fraction = 0.3;
  plan.bins = 2;  // the pilot: ceil(0.3 x 10) = 3, or 2 per filled bin = 4 if both are filled
  TableCost t = estimate_table_cost(P, 200.0, plan, hand_rate());
  const double full = 33423 * 1.1e-4, enc = 19099 * 1.1e-4;
  EXPECT_EQ(t.units, 10u);
  EXPECT_EQ(t.pilot_min, 3u);
  EXPECT_EQ(t.pilot_max, 4u);
  EXPECT_EQ(t.tilted_min, 10u);  // tilt_reuse 0: every patch its own tilted bed
  EXPECT_EQ(t.tilted_max, 10u);
  EXPECT_NEAR(t.units_core_s(true), 10 * full, 1e-9);
  EXPECT_NEAR(t.units_core_s(false), 10 * full, 1e-9);
  EXPECT_NEAR(t.units_wall_s(1, true), 10 * full, 1e-9);
  // 4 cores: pilot 3 -> 1 wave, the other 7 -> 2; pilot 4 -> 1, 6 -> 2: 3 patch times.
  EXPECT_NEAR(t.units_wall_s(4, true), 3 * full, 1e-9);
  // 3 cores: pilot 3 -> 1 + ceil(7/3) = 4 waves; pilot 4 -> 2 + 2 = 4.
  EXPECT_NEAR(t.units_wall_s(3, true), 4 * full, 1e-9);

  // tilt_reuse 10 deg below a 35 deg friction angle: slopes round to 0, 10, 20 or 30 deg, so at
  // least 4 tilted beds (every |a0| in one bin) and at most one per patch.
  P.tilt_reuse_deg = 10;
  plan.friction_angle_deg = dem::kSeedFrictionAngleDeg;  // 35 deg
  t = estimate_table_cost(P, 200.0, plan, hand_rate());
  EXPECT_EQ(t.tilted_min, 4u);
  EXPECT_EQ(t.tilted_max, 10u);
  EXPECT_NEAR(t.units_core_s(false), 10 * enc + 4 * (full - enc), 1e-9);
  EXPECT_NEAR(t.units_core_s(true), 10 * full, 1e-9);
  // Fewest beds on 4 cores, pilot 4 (the worse): the 4 builders in one wave, 0 reusing pilot
  // patches, then 6 reusing in 2 waves: full + 2 enc (pilot 3: the 3 builders, 7 reusing in 2 waves).
  EXPECT_NEAR(t.units_wall_s(4, false), full + 2 * enc, 1e-9);

  const auto lines = table_cost_lines(t, {4}, false);
  std::string all;
  for (const auto& l : lines) all += l + "\n";
  EXPECT_NE(all.find("units: 10 patches of 1000 grains"), std::string::npos) << all;
  EXPECT_NE(all.find("tilted and settled beds: 4-10"), std::string::npos) << all;
  EXPECT_NE(all.find("wall on 4 cores"), std::string::npos) << all;
  EXPECT_NE(all.find("core-hours"), std::string::npos) << all;
  // The active set (PatchProtocol's default) adds a projection from its measured ratios.
  ASSERT_TRUE(t.patch.active_set);
  EXPECT_NE(all.find("with the active set, at the measured ratio"), std::string::npos) << all;
  P.active_set = dem::ActiveSet{};
  std::string off;
  for (const auto& l : table_cost_lines(estimate_table_cost(P, 200.0, plan, hand_rate()), {4}, false)) off += l + "\n";
  EXPECT_EQ(off.find("with the active set"), std::string::npos) << off;
}

// The estimate's time step is the engine's, for each contact law, on the grains the bed draws.
TEST(StudyCost, TimeStepIsTheEnginesForBothContactLaws) {
  for (const auto law : {dem::ContactLaw::constant_stiffness, dem::ContactLaw::seed_table}) {
    dem::PatchProtocol P;
    P.bed.count = 60;
    P.params.Lx = P.params.Ly = 1.2;
    P.params.contact_law = law;
    const PatchCost c = estimate_patch_cost(P, 3600.0);
    const std::vector<double> radii = dem::sample_radii(P.bed, P.seed);
    double H = 0;
    const auto pos = dem::place_in_column(radii, P.params.Lx, P.params.Ly, P.bed.column_fraction, P.seed, &H);
    const dem::DemSystem s(P.params, radii, pos, P.bed.bulk_density / P.bed.packing_fraction);
    EXPECT_DOUBLE_EQ(c.dt_s, s.dt()) << dem::to_string(law);
    EXPECT_DOUBLE_EQ(c.k_n, s.k_n()) << dem::to_string(law);
  }
  // The seed's table: k_n = mu_min w0^2 with w0 = C_min / (2 zeta mu_min), so dt = (pi/N) / w0
  // does not depend on the grain mass; eps_n = 0.55 gives zeta = 0.186943, C_min = 9.78 kg/s.
  dem::PatchProtocol P;
  P.bed.count = 60;
  P.bed.r_min = P.bed.r_max = 0.1;
  P.bed.grain_density = 1.0 / (4.0 / 3.0 * M_PI * 1e-3);  // 1 kg grains: mu_min = 0.5 kg
  P.params.contact_law = dem::ContactLaw::seed_table;
  const double w0 = 9.78 / (2 * 0.1869426420557346 * 0.5);
  EXPECT_NEAR(estimate_patch_cost(P, 3600.0).dt_s, M_PI / 30 / w0, 1e-12);
}

// The stages counted are the ones run_patch integrates: a tiny patch run to the end takes the
// estimated steps (tilt, settle, encounter), and its bed build lies in the estimated range.
TEST(StudyCost, CountedStepsAreThoseOfARealPatch) {
  const std::string dir = ::testing::TempDir() + "tidesurf_study_cost";
  fs::remove_all(dir);
  dem::PatchProtocol P;
  P.bed.count = 50;
  P.params.Lx = P.params.Ly = 1.2;
  P.params.contact_law = dem::ContactLaw::constant_stiffness;
  P.params.expected_speed = 0.001;
  P.tilt_time = 10;
  P.settle_time = 7;
  P.record_interval = 30;
  P.threads = 1;
  P.cache_dir = dir + "/beds";
  const Vec3 a0(1e-5, 0, -1e-4);
  const double t0 = -50, t1 = 70;
  const dem::PatchRun run = dem::run_patch(P, [a0](double) { return a0; }, t0, t1, dir + "/work");
  const PatchCost c = estimate_patch_cost(P, t1 - t0);
  EXPECT_DOUBLE_EQ(run.dt, c.dt_s);
  EXPECT_NEAR(static_cast<double>(run.steps_this_run), c.patch_steps(), 2) << "tilt " << c.tilt.steps << ", settle "
                                                                            << c.settle.steps << ", encounter "
                                                                            << c.encounter.steps;
  ASSERT_GT(run.bed.steps, 0);  // built in this run
  EXPECT_GE(static_cast<double>(run.bed.steps), 0.99 * c.bed_steps(false));
  EXPECT_LE(static_cast<double>(run.bed.steps), 1.01 * c.bed_steps(true));
  fs::remove_all(dir);
}

// The progress line's time left: equal units on the first free thread.
TEST(WorkUnitsLeft, ScheduleOfEqualUnits) {
  // Two threads, units of 60 s, one running for 10 s and one for 0 s, 3 queued: the threads
  // free at 50 and 60 s; the queued end at 110, 120 and 170 s.
  EXPECT_DOUBLE_EQ(work_units_left_s(3, {10, 0}, 60, 2), 170);
  EXPECT_DOUBLE_EQ(work_units_left_s(0, {10}, 60, 2), 50);
  EXPECT_DOUBLE_EQ(work_units_left_s(0, {90}, 60, 1), 0);  // past its estimate: ends now
  EXPECT_DOUBLE_EQ(work_units_left_s(4, {}, 30, 3), 60);
  EXPECT_TRUE(std::isnan(work_units_left_s(2, {}, 0, 1)));
}

TEST(StudyCost, FrictionAngleIsTheSeedsOneConstant) {
  // The study's declared default, the cost plan's and dem.patch's facet choice all read
  // dem::kSeedFrictionAngleDeg (no 35 written anywhere else).
  EXPECT_EQ(dem::kSeedFrictionAngleDeg, 35.0);
  EXPECT_EQ(TablePlan{}.friction_angle_deg, dem::kSeedFrictionAngleDeg);
  const ParamSpec* f = ResurfacingStudy::info().parameters.find("friction_angle");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->default_text, "35 deg");
  EXPECT_NEAR(parse_quantity(f->default_text).si, deg_to_rad(dem::kSeedFrictionAngleDeg), 1e-15);
  const ParamSpec* facet = DemPatch::info().parameters.find("facet");
  ASSERT_NE(facet, nullptr);
  EXPECT_NE(facet->description.find("35 deg"), std::string::npos) << facet->description;
}

// The progress line's guess of a patch's wall: this batch's finished patches first, then the
// earlier round's, and only then the cost model, said to be an upper bound when a shortcut is
// on (the adaptive round of the Apophis table was announced at ~35 min a patch; it took 3-9 min).
TEST(StudyCost, UnitTimeGuessPrefersMeasuredWallsOverTheModel) {
  PatchCost cost;
  cost.active_set = true;
  UnitTimeGuess g = guess_unit_time(cost, 2000.0, {300.0, 0.0, 500.0}, {100.0});
  EXPECT_DOUBLE_EQ(g.seconds, 400.0);  // the unmeasured (0) entry is not counted
  EXPECT_EQ(g.basis, "mean of 2 finished earlier");
  g = guess_unit_time(cost, 2000.0, {}, {200.0, 400.0, 0.0});
  EXPECT_DOUBLE_EQ(g.seconds, 300.0);
  EXPECT_EQ(g.basis, "mean of the 2 patches of the earlier round");
  g = guess_unit_time(cost, 2000.0, {}, {});
  EXPECT_DOUBLE_EQ(g.seconds, 2000.0);
  EXPECT_NE(g.basis.find("upper bound"), std::string::npos) << g.basis;
  cost.active_set = false;
  g = guess_unit_time(cost, 2000.0, {}, {});
  EXPECT_EQ(g.basis, "estimated");
}
