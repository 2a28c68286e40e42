// Issue 18, class 6: physical sanity. A perigee inside the Earth and an orbit faster than light
// ran to exit 0 before.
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
                        Case{"v_inf=400000 km/s", "v_inf=100 km/s", "not below the speed of light", "v_inf"}}) {
    Result r = run("validate " + s + " --set 'components.earth." + c.bad + "'");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr(c.message));
    EXPECT_THAT(r.output, HasSubstr("components.earth." + c.key));
    r = run("validate " + s + " --set 'components.earth." + c.good + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
  }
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
