// output's particle writer (components/output/particles_vtp.hpp), which dem.patch's snapshots
// use: what it writes is read back with VTK's reader, value for value, and arrays of
// different lengths are refused before anything is written.
#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "components/output/particles_vtp.hpp"

using namespace tidesurf;

namespace {
ParticleSnapshot three_particles() {
  ParticleSnapshot s;
  s.position = {Vec3(0.1, 0.2, 0.3), Vec3(-1.5, 2.25, 1e-7), Vec3(3, 4, 5)};
  s.radius = {0.05, 0.0625, 0.17};
  s.velocity = {Vec3(1e-3, -2e-3, 0), Vec3(0, 0, 0), Vec3(-0.5, 0.25, 1.0 / 3.0)};
  s.displacement = {Vec3(0, 0, 0), Vec3(0.2, 0, -0.1), Vec3(1e-12, 2e-12, 3e-12)};
  s.moved = {0, 1, 0};
  return s;
}
}  // namespace

TEST(ParticlesVtp, WrittenValuesReadBackExactly) {
  const std::string path = testing::TempDir() + "/tidesurf_particles_vtp.vtp";
  const ParticleSnapshot s = three_particles();
  write_particles_vtp(path, s);
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  vtkPolyData* poly = r->GetOutput();
  ASSERT_EQ(poly->GetNumberOfPoints(), 3);
  EXPECT_EQ(poly->GetNumberOfVerts(), 3);  // one vertex cell per particle: ParaView draws them
  vtkPointData* pd = poly->GetPointData();
  vtkDataArray* radius = pd->GetArray("radius_m");
  vtkDataArray* velocity = pd->GetArray("velocity_mps");
  vtkDataArray* displacement = pd->GetArray("displacement_m");
  vtkDataArray* moved = pd->GetArray("moved");
  ASSERT_TRUE(radius && velocity && displacement && moved);
  EXPECT_EQ(velocity->GetNumberOfComponents(), 3);
  EXPECT_TRUE(vtkIntArray::SafeDownCast(moved) != nullptr);
  // Binary doubles: the bits come back, so equality is the test.
  for (vtkIdType i = 0; i < 3; ++i) {
    double p[3];
    poly->GetPoint(i, p);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(p[k], s.position[i][k]) << "particle " << i;
      EXPECT_EQ(velocity->GetComponent(i, k), s.velocity[i][k]) << "particle " << i;
      EXPECT_EQ(displacement->GetComponent(i, k), s.displacement[i][k]) << "particle " << i;
    }
    EXPECT_EQ(radius->GetTuple1(i), s.radius[i]);
    EXPECT_EQ(moved->GetTuple1(i), s.moved[i]);
  }
  std::filesystem::remove(path);
}

TEST(ParticlesVtp, ArraysOfDifferentLengthsAreRefusedNamingTheFile) {
  const std::string path = testing::TempDir() + "/tidesurf_particles_vtp_bad.vtp";
  ParticleSnapshot s = three_particles();
  s.moved.pop_back();
  try {
    write_particles_vtp(path, s);
    FAIL() << "accepted 3 positions and 2 moved flags";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("2 moved flags"), std::string::npos) << what;
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}
