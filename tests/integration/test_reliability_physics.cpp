// Issue 18, class 6: physical sanity. A perigee inside the Earth and an orbit faster than light
// ran to exit 0 before; so did a flyby inside the Roche limit, lofting facets, a shooting whose
// run missed its target and a coarse RK4 step, all without a word.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/integration/cli_helpers.hpp"

using namespace tidesurf::testing_cli;
using ::testing::HasSubstr;

namespace {
const std::string kBase =
    "time: {start: -1 h, stop: 1 h, sync: 600 s}\n"
    "components:\n"
    "  earth: {type: ephemeris.hyperbola}\n"
    "  out: {type: output.csv, channels: [earth.distance]}\n";
}  // namespace

TEST(ReliabilityPhysics, APerigeeInsideTheEarthAndSpeedsAboveLightAreExit2) {
  std::string dir = temp_dir("rel_physics");
  std::string s = write(dir + "/s.yaml", kBase);
  struct Case {
    std::string bad, good, message, key;
  };
  for (const auto& c : {Case{"perigee_radius=1 km", "perigee_radius=6400 km", "is inside the planet", "perigee_radius"},
                        Case{"v_inf=400000 km/s", "v_inf=100 km/s", "not below the speed of light", "v_inf"},
                        Case{"v_inf=299792.458 km/s", "v_inf=0 km/s", "not below the speed of light", "v_inf"},
                        Case{"v_inf=-1 km/s", "v_inf=1 km/s", "v_inf", "v_inf"}}) {
    Result r = run("validate " + s + " --set 'components.earth." + c.bad + "'");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr(c.message));
    EXPECT_THAT(r.output, HasSubstr("components.earth." + c.key));
    r = run("validate " + s + " --set 'components.earth." + c.good + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
  }
}

namespace {
// A 400 x 300 x 200 m box of 2 g/cm^3 (farthest vertex 269.3 m, surface gravity ~1e-4 m/s^2;
// three different moments, so Earth's torque acts) flying by Earth on the default hyperbola:
// a dynamics run of a fraction of a second.
void write_box(const std::string& dir) {
  write(dir + "/box.obj", "v -2 -1.5 -1\nv 2 -1.5 -1\nv 2 1.5 -1\nv -2 1.5 -1\nv -2 -1.5 1\nv 2 -1.5 1\nv 2 1.5 1\n"
                          "v -2 1.5 1\nf 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\n"
                          "f 3 8 7\nf 4 1 5\nf 4 5 8\n");
}
std::string flyby(const std::string& dir, const std::string& spin, const std::string& earth,
                  const std::string& sync = "60 s") {
  write_box(dir);
  return write(dir + "/flyby.yaml", "time: {start: -1 h, stop: 1 h, sync: " + sync + "}\ncomponents:\n"
               "  shape: {type: body.shape, file: box.obj, unit: 100 m, density: 2000 kg/m^3}\n"
               "  gravity: {type: gravity.polyhedron}\n"
               "  spin: {" + spin + "}\n"
               "  earth: {type: ephemeris.hyperbola" + earth + "}\n"
               "  surface: {type: surface.acceleration}\n"
               "  table: {type: output.facets_csv}\n");
}
const std::string kCvodeX = "type: spin.cvode, orientation.earth_axis: x";

// The manifest's "warnings" list, as its lines (empty when it holds none).
std::string manifest_warnings(const std::string& out) {
  const std::string m = read(out + "/manifest.json");
  const auto at = m.find("\"warnings\": ");
  if (at == std::string::npos) return "NO WARNINGS LIST";
  return m.substr(at, m.find(']', at) - at + 1);
}
}  // namespace

// Inside the fluid Roche limit (21,797 km at 2 g/cm^3; 15,000 km here) the run goes through with
// a warning in the console and in manifest.json; at Apophis's 38,011 km there is none.
TEST(ReliabilityPhysics, InsideTheRocheLimitIsAWarningInConsoleAndManifest) {
  std::string dir = temp_dir("rel_roche");
  Result r = run("run " + flyby(dir, kCvodeX, ", perigee_radius: 15000 km") + " --out " + dir + "/in");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("surface: warning: Earth comes within 15000 km (2.352 Earth radii) at t = 0 h"));
  EXPECT_THAT(r.output, HasSubstr("inside the fluid Roche limit 21797 km (3.417 Earth radii"));
  EXPECT_THAT(r.output, HasSubstr("1 warning (also in manifest.json"));
  EXPECT_THAT(manifest_warnings(dir + "/in"), HasSubstr("inside the fluid Roche limit"));
  EXPECT_THAT(manifest_warnings(dir + "/in"), ::testing::Not(HasSubstr("lofting")));
  r = run("run " + flyby(dir, kCvodeX, "") + " --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("warning")));
  EXPECT_EQ(manifest_warnings(dir + "/out"), "\"warnings\": []");
}

// Lofting facets (n . a_net > 0): the box spinning about z in 30 min throws grains off its sides
// (centrifugal ~2e-3 m/s^2 against ~1e-4 of gravity); its top and bottom stay.
TEST(ReliabilityPhysics, LoftingFacetsAreAWarningInConsoleAndManifest) {
  std::string dir = temp_dir("rel_lofting");
  write_box(dir);
  auto scene = [&](const std::string& period) {
    return write(dir + "/s.yaml", "time: {start: 0 s, stop: 0 s}\ncomponents:\n"
                                  "  shape: {type: body.shape, file: box.obj, unit: 100 m, density: 2000 kg/m^3}\n"
                                  "  gravity: {type: gravity.polyhedron}\n"
                                  "  spin: {type: spin.uniform, period: " + period + "}\n"
                                  "  surface: {type: surface.acceleration}\n"
                                  "  table: {type: output.facets_csv}\n");
  };
  Result r = run("run " + scene("0.5 h") + " --out " + dir + "/fast");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("surface: warning: 8 of 12 facets are lofting at some time"));
  EXPECT_THAT(manifest_warnings(dir + "/fast"), HasSubstr("facets are lofting"));
  r = run("run " + scene("30.6 h") + " --out " + dir + "/slow");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(manifest_warnings(dir + "/slow"), "\"warnings\": []");
}

// A shooting whose run misses the target attitude is exit 1 naming the target, the residual and
// the key to change. CVODE at rtol 1e-6 stalls within 2 Newton iterations (4e-3 -> 3e-7 ->
// 7e-7 rad), the fallback at rtol 1e-13 meets 1e-10 rad, and the run's own integrator then
// misses it (7e-7 rad): exit 0 before. At rtol 1e-10 the same 2 iterations reach 4e-15 rad.
TEST(ReliabilityPhysics, AShootingResidualAboveItsTargetIsExit1) {
  std::string dir = temp_dir("rel_shooting");
  const std::string two = kCvodeX + ", shooting.max_iterations: 2";
  Result r = run("run " + flyby(dir, two + ", rtol: 1e-6", "") + " --out " + dir + "/loose");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("the run meets the target attitude of Earth on body +x at t = 0 s only to"));
  EXPECT_THAT(r.output, HasSubstr("above shooting.tolerance 1e-10 rad"));
  EXPECT_THAT(r.output, HasSubstr("tighten rtol (now 1e-06"));
  EXPECT_THAT(read(dir + "/loose/manifest.json"), HasSubstr("\"status\": \"failed\""));
  r = run("run " + flyby(dir, two, "") + " --out " + dir + "/default --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// spin.rk4 warns when its step is above 1/100 of the encounter time scale (51.2 s on the default
// hyperbola; components/spin/step_rule.hpp): 120 s does, the default 10 s does not.
TEST(ReliabilityPhysics, ACoarseFixedStepIsAWarning) {
  std::string dir = temp_dir("rel_coarse");
  Result r = run("run " + flyby(dir, "type: spin.rk4, step: 120 s, orientation.earth_axis: x", "", "120 s") +
                 " --out " + dir + "/coarse");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("spin: warning: step 120 s is coarse against the encounter"));
  EXPECT_THAT(r.output, HasSubstr("lower step to 51.21 s or less"));
  EXPECT_THAT(manifest_warnings(dir + "/coarse"), HasSubstr("is coarse against the encounter"));
  r = run("run " + flyby(dir, "type: spin.rk4, orientation.earth_axis: x", "", "120 s") + " --out " + dir + "/fine");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(manifest_warnings(dir + "/fine"), "\"warnings\": []");
}

// Earth inside the planet in an ephemeris table (here a table in m read as km: 38 km away), or
// inside the body itself, is exit 2 naming the key.
TEST(ReliabilityPhysics, ATableInsideTheEarthAndAnOrbitThroughTheBodyAreExit2) {
  std::string dir = temp_dir("rel_inside");
  std::string table = "t_s,x_km,y_km,z_km,vx_kmps,vy_kmps,vz_kmps\n";
  for (int k = -6; k <= 6; ++k)
    table += std::to_string(k * 600) + ",38," + std::to_string(0.0074 * k * 600) + ",0,0,0.0074,0\n";
  write(dir + "/t.csv", table);
  std::string s = write(dir + "/s.yaml", "time: {start: -1 h, stop: 1 h, sync: 600 s}\ncomponents:\n"
                                         "  earth: {type: ephemeris.table, file: t.csv}\n"
                                         "  out: {type: output.csv, channels: [earth.distance]}\n");
  Result r = run("run " + s + " --out " + dir + "/t");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("components.earth.file"));
  EXPECT_THAT(r.output, HasSubstr("the closest row, at t = 0 h, puts Earth 38 km from the asteroid, inside the planet"));
  // A planet of 10 m radius 50 m from the centre of a box whose corners reach 269 m.
  r = run("run " + flyby(dir, "type: spin.cvode", ", perigee_radius: 0.05 km, planet_radius: 0.01 km") + " --out " + dir + "/b");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("components.surface.tide"));
  EXPECT_THAT(r.output, HasSubstr("inside the body (its farthest vertex is at 269.3 m)"));
}

// Issue 18, class 7: a finished sweep case is skipped only if its input files are byte-identical.
TEST(ReliabilityInputs, AnEditedInputFileIsRecomputed) {
  std::string dir = temp_dir("rel_inputs");
  Result r = run("run " + source("scenarios/apophis_2029_trajectory.yaml") + " --out " + dir +
                 "/h --quiet --set time.sync=600s --set time.start=-2h --set time.stop=2h");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::string table = read(dir + "/h/trajectory.csv");
  write(dir + "/table.csv", table);
  std::string s = write(dir + "/s.yaml",
                        "time: {start: -1 h, stop: 1 h, sync: 600 s}\n"
                        "components:\n"
                        "  earth: {type: ephemeris.table, file: table.csv}\n"
                        "  out: {type: output.csv, channels: [earth.distance]}\n"
                        "sweep:\n  cases:\n    a: {time.sync: 600 s}\n    b: {time.sync: 300 s}\n");
  r = run("run " + s + " --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("(2 cases, 2 run)"));
  r = run("run " + s + " --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("(2 cases, 0 run)"));
  double before = read_csv(dir + "/out/a/out.csv")[6][1];  // t = 0
  // The same table with perigee 1000 km farther along +x: an edited input, same scenario text.
  std::string header;
  auto rows = read_csv(dir + "/h/trajectory.csv", &header);
  std::string edited = header + "\n";
  for (const auto& row : rows) {
    for (size_t k = 0; k < row.size(); ++k) {
      char cell[64];
      std::snprintf(cell, sizeof cell, "%s%.15g", k ? "," : "", k == 1 ? row[k] + 1e6 : row[k]);
      edited += cell;
    }
    edited += "\n";
  }
  write(dir + "/table.csv", edited);
  r = run("run " + s + " --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("(2 cases, 2 run)")) << "an edited table must be recomputed";
  EXPECT_NEAR(read_csv(dir + "/out/a/out.csv")[6][1] - before, 1e6, 1.0) << "perigee is on +x: 1000 km farther";
}

// Issue 18, class 8: mesh messages that misled.
TEST(ReliabilityMeshes, MessagesNameTheRealKeyAndTheRealProblem) {
  std::string dir = temp_dir("rel_mesh_msgs");
  auto scenario = [&](const std::string& file) {
    return write(dir + "/s.yaml", "time: {start: 0 s, stop: 0 s}\ncomponents:\n"
                                  "  shape: {type: body.shape, file: " + file + ", unit: 1 m, density: 1 kg/m^3}\n"
                                  "  gravity: {type: gravity.polyhedron}\n"
                                  "  spin: {type: spin.uniform, period: 1e6 h}\n"
                                  "  surface: {type: surface.acceleration}\n"
                                  "  table: {type: output.facets_csv}\n");
  };
  std::filesystem::create_directories(dir + "/folder.obj");
  Result r = run("validate " + scenario("folder.obj"));
  if (r.exit_code == 0) r = run("run " + scenario("folder.obj") + " --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("is a folder, not a shape file"));
  // A cube whose vertex 9 repeats vertex 1: the hint names body.shape's real key.
  write(dir + "/dup.obj", "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\nv -1 -1 -1\n"
                          "f 9 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\n"
                          "f 4 1 5\nf 4 5 8\n");
  r = run("run " + scenario("dup.obj") + " --out " + dir + "/out2");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("weld: true"));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("weld_duplicates")));
}

namespace {
// The cube [-1, 1]^3 m shifted by (dx, 0, 0), as OBJ lines with vertex numbers from `first`.
std::string cube_obj(double dx, int first) {
  std::string s;
  const int c[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};
  for (const auto& v : c) s += "v " + std::to_string(v[0] + dx) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
  const int f[12][3] = {{1, 3, 2}, {1, 4, 3}, {5, 6, 7}, {5, 7, 8}, {1, 2, 6}, {1, 6, 5},
                        {2, 3, 7}, {2, 7, 6}, {3, 4, 8}, {3, 8, 7}, {4, 1, 5}, {4, 5, 8}};
  for (const auto& t : f)
    s += "f " + std::to_string(t[0] + first - 1) + " " + std::to_string(t[1] + first - 1) + " " +
         std::to_string(t[2] + first - 1) + "\n";
  return s;
}
}  // namespace

TEST(ReliabilityMeshes, SeveralPiecesAndSelfIntersectionAreErrorsUnlessAllowed) {
  std::string dir = temp_dir("rel_mesh_pieces");
  write(dir + "/apart.obj", cube_obj(0, 1) + cube_obj(5, 9));    // two disjoint cubes
  write(dir + "/overlap.obj", cube_obj(0, 1) + cube_obj(1, 9));  // two cubes sharing half their volume
  auto scenario = [&](const std::string& file, const std::string& extra) {
    return write(dir + "/s.yaml", "time: {start: 0 s, stop: 0 s}\ncomponents:\n"
                                  "  shape: {type: body.shape, file: " + file + ", unit: 1 m, density: 1 kg/m^3" + extra + "}\n"
                                  "  gravity: {type: gravity.point_mass}\n"
                                  "  spin: {type: spin.uniform, period: 1e6 h}\n"
                                  "  surface: {type: surface.acceleration}\n"
                                  "  table: {type: output.facets_csv}\n");
  };
  Result r = run("run " + scenario("apart.obj", "") + " --out " + dir + "/a");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("2 separate closed pieces"));
  EXPECT_THAT(r.output, HasSubstr("allow_pieces: true"));
  r = run("run " + scenario("apart.obj", ", allow_pieces: true") + " --out " + dir + "/b");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  r = run("run " + scenario("overlap.obj", ", allow_pieces: true") + " --out " + dir + "/c");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("intersecting facet pairs"));
  EXPECT_THAT(r.output, HasSubstr("allow_self_intersection: true"));
  r = run("run " + scenario("overlap.obj", ", allow_pieces: true, allow_self_intersection: true") + " --out " + dir + "/d");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}
