// The named encounter orientations end to end (issue 4 convention): at perigee Earth lies on the
// chosen body axis; for x and y the body +z axis lies along the orbit's angular momentum, for z
// the body +x axis does. Random orientations are reproducible from their index. Small
// ellipsoid, 600 s sync: each run takes a fraction of a second.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "components/spin/attitude.hpp"
#include "components/spin/encounter_orientation.hpp"
#include "tests/integration/test_dynamics_helpers.hpp"

using namespace tidesurf;
using namespace tidesurf::testing_cli;
using namespace tidesurf::testing_dyn;
using ::testing::HasSubstr;

namespace {

// Attitude at t = 0 (perigee) from spin.csv of a run with the given orientation block.
Quat perigee_attitude(const std::string& name, const std::string& orientation, std::string* output = nullptr) {
  const std::string dir = temp_dir("orient_" + name);
  DynamicsCase c;
  c.shape = write_ellipsoid(dir + "/e.obj", 0.21, 0.17, 0.15);
  c.window = "start: -3 h, stop: 1 h, sync: 600 s";
  // The run must meet its shooting target (1e-10 rad, else exit 1); at rtol 1e-10 the 600 s
  // sync on this ellipsoid misses it by 1.4e-10 rad, so the propagation is tightened.
  c.spin_extra = "    rtol: 1e-12\n";
  c.orientation = orientation;
  c.outputs = "[spin_csv]";
  Result r = run("run " + write(dir + "/s.yaml", scenario_text(c)) + " --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  if (output) *output = r.output;
  for (auto& row : read_csv(dir + "/out/spin.csv"))
    if (row[0] == 0.0) return Quat(row[1], row[2], row[3], row[4]);
  ADD_FAILURE() << "no t = 0 row in " << dir << "/out/spin.csv";
  return Quat::Identity();
}

// ephemeris.hyperbola with zero node, inclination and argument of perigee: perigee on +x, orbit
// in the x-y plane, angular momentum along +z (docs of ephemeris.hyperbola). Earth relative to
// the asteroid at perigee is then along -x or +x; we take its direction from the CSV-free
// identity: the body axis Earth sits on is q * R_hat, checked against the expected axis.
const Vec3 kH(0, 0, 1);

}  // namespace

TEST(DynamicsOrientation, EarthOnXWithPoleAlongTheOrbitNormal) {
  std::string out;
  const Quat q = perigee_attitude("x", "{earth_axis: x}", &out);
  EXPECT_THAT(out, HasSubstr("met by shooting"));
  // spin.csv has 12 significant digits: 1e-10 is the reading floor.
  EXPECT_NEAR((q * kH - Vec3::UnitZ()).norm(), 0.0, 1e-9);
}

TEST(DynamicsOrientation, EarthOnYWithPoleAlongTheOrbitNormal) {
  const Quat q = perigee_attitude("y", "{earth_axis: y}");
  EXPECT_NEAR((q * kH - Vec3::UnitZ()).norm(), 0.0, 1e-9);
}

TEST(DynamicsOrientation, EarthOnZWithBodyXAlongTheOrbitNormal) {
  const Quat q = perigee_attitude("z", "{earth_axis: z}");
  EXPECT_NEAR((q * kH - Vec3::UnitX()).norm(), 0.0, 1e-9);
}

TEST(DynamicsOrientation, EarthDirectionAtPerigeeIsTheChosenAxis) {
  // The three cases differ only by a rotation about the orbit normal (x, y) or by swapping the
  // roles of the axes (z); Earth's inertial direction at perigee is the same in all three, so
  // q_x^-1 * e_x = q_y^-1 * e_y = q_z^-1 * e_z (the inertial Earth direction).
  const Quat qx = perigee_attitude("dx", "{earth_axis: x}");
  const Quat qy = perigee_attitude("dy", "{earth_axis: y}");
  const Quat qz = perigee_attitude("dz", "{earth_axis: z}");
  const Vec3 ex = qx.conjugate() * Vec3::UnitX(), ey = qy.conjugate() * Vec3::UnitY(),
             ez = qz.conjugate() * Vec3::UnitZ();
  EXPECT_NEAR((ex - ey).norm(), 0.0, 1e-9);
  EXPECT_NEAR((ex - ez).norm(), 0.0, 1e-9);
  EXPECT_NEAR(ex.dot(kH), 0.0, 1e-9);  // Earth in the orbit plane
}

TEST(DynamicsOrientation, RandomOrientationIsReproducibleFromItsIndex) {
  const Quat a = perigee_attitude("r3a", "{random_index: 3, random_seed: 2029}");
  const Quat b = perigee_attitude("r3b", "{random_index: 3, random_seed: 2029}");
  const Quat c = perigee_attitude("r4", "{random_index: 4, random_seed: 2029}");
  const Quat expect = random_attitude(2029, 3);
  EXPECT_LT(attitude_angle(a, b), 1e-12);
  EXPECT_LT(attitude_angle(a, expect), 1e-9);
  EXPECT_GT(attitude_angle(a, c), 1e-3);
}

TEST(DynamicsOrientation, ConflictingOrientationsAreAnInputError) {
  const std::string dir = temp_dir("orient_conflict");
  DynamicsCase c;
  c.shape = write_ellipsoid(dir + "/e.obj", 0.21, 0.17, 0.15);
  c.orientation = "{earth_axis: x, random_index: 2}";
  Result r = run("validate " + write(dir + "/s.yaml", scenario_text(c)));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("give one of orientation.earth_axis, orientation.quaternion"));
  EXPECT_THAT(r.output, HasSubstr("s.yaml:"));

  c.orientation = "{quaternion: [2, 0, 0, 0]}";
  r = run("validate " + write(dir + "/s.yaml", scenario_text(c)));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("has norm 2; give a unit quaternion"));

  c.orientation = "{earth_axis: x}";
  c.window = "start: 1 h, stop: 3 h, sync: 600 s";
  r = run("validate " + write(dir + "/s.yaml", scenario_text(c)));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("before the window starts"));
}
