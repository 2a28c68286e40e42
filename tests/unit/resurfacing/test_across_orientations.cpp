// Per facet over orientations: the probability of >= 3 % and the mean expected resurfacing,
// against a hand count on four facets and three orientations; and the arrays' round trip
// through a VTK XML PolyData file (written by the study's writer, read by VTK's reader).
#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <array>
#include <cmath>
#include <filesystem>

#include "components/resurfacing/resurfacing_statistics.hpp"
#include "components/resurfacing/surface_arrays.hpp"
#include "framework/errors.hpp"

using namespace tidesurf;

TEST(AcrossOrientations, ProbabilityAndMeanAreTheHandCount) {
  const double nan = std::nan("");
  // facet:               0    1    2    3
  const std::vector<std::vector<double>> pct = {{0.0, 3.0, 5.0, nan},
                                                {1.0, 2.9, 7.0, nan},
                                                {4.0, 3.1, nan, nan}};
  const AcrossOrientations a = across_orientations(pct, 3.0);
  // facet 0: 4.0 only is >= 3 -> 1/3; mean 5/3. facet 1: 3.0 and 3.1 -> 2/3; mean 9/3.
  // facet 2: lofting in the third -> 2 counted, both >= 3 -> 1; mean 6. facet 3: none counted.
  EXPECT_DOUBLE_EQ(a.probability_ge_threshold[0], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(a.mean_pct[0], 5.0 / 3.0);
  EXPECT_DOUBLE_EQ(a.probability_ge_threshold[1], 2.0 / 3.0);
  EXPECT_NEAR(a.mean_pct[1], 3.0, 1e-15);
  EXPECT_EQ(a.orientations_counted[2], 2);
  EXPECT_DOUBLE_EQ(a.probability_ge_threshold[2], 1.0);
  EXPECT_DOUBLE_EQ(a.mean_pct[2], 6.0);
  EXPECT_EQ(a.orientations_counted[3], 0);
  EXPECT_TRUE(std::isnan(a.probability_ge_threshold[3]));
  EXPECT_THROW(across_orientations({{1.0, 2.0}, {1.0}}, 3.0), RunError);
}

TEST(AcrossOrientations, ArraysGoIntoASurfaceFileAndVtkReadsThemBack) {
  const std::string dir = ::testing::TempDir() + "tidesurf_surface_arrays";
  std::filesystem::create_directories(dir);
  // Two triangles with one existing array (kept) and one the study replaces.
  vtkNew<vtkPoints> pts;
  for (const auto& p : {std::array<double, 3>{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}) pts->InsertNextPoint(p.data());
  vtkNew<vtkCellArray> tris;
  vtkIdType a[3] = {0, 1, 2}, b[3] = {1, 3, 2};
  tris->InsertNextCell(3, a);
  tris->InsertNextCell(3, b);
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetPolys(tris);
  for (const char* name : {"slope_deg", "probability_ge3_pct"}) {
    vtkNew<vtkDoubleArray> v;
    v->SetName(name);
    v->InsertNextValue(10);
    v->InsertNextValue(20);
    poly->GetCellData()->AddArray(v);
  }
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName((dir + "/base.vtp").c_str());
  w->SetInputData(poly);
  ASSERT_EQ(w->Write(), 1);

  const AcrossOrientations x = across_orientations({{0.0, 5.0}, {4.0, 1.0}}, 3.0);
  std::vector<double> prob{100 * x.probability_ge_threshold[0], 100 * x.probability_ge_threshold[1]};
  write_with_cell_arrays(dir + "/base.vtp", dir + "/surface.vtp",
                         {{"probability_ge3_pct", prob}, {"mean_expected_resurfacing_pct", x.mean_pct}});
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName((dir + "/surface.vtp").c_str());
  r->Update();
  vtkCellData* cd = r->GetOutput()->GetCellData();
  ASSERT_NE(cd->GetArray("probability_ge3_pct"), nullptr);
  ASSERT_NE(cd->GetArray("mean_expected_resurfacing_pct"), nullptr);
  ASSERT_NE(cd->GetArray("slope_deg"), nullptr);  // the base file's arrays stay
  EXPECT_EQ(cd->GetArray("probability_ge3_pct")->GetComponent(0, 0), 50.0);
  EXPECT_EQ(cd->GetArray("probability_ge3_pct")->GetComponent(1, 0), 50.0);
  EXPECT_EQ(cd->GetArray("mean_expected_resurfacing_pct")->GetComponent(0, 0), 2.0);
  EXPECT_EQ(cd->GetArray("mean_expected_resurfacing_pct")->GetComponent(1, 0), 3.0);
  EXPECT_EQ(cd->GetArray("slope_deg")->GetComponent(1, 0), 20.0);
  EXPECT_EQ(read_cell_arrays(dir + "/surface.vtp", {"mean_expected_resurfacing_pct"})[0], x.mean_pct);
  EXPECT_THROW(write_with_cell_arrays(dir + "/base.vtp", dir + "/bad.vtp", {{"short", {1.0}}}), RunError);
  EXPECT_THROW(read_cell_arrays(dir + "/surface.vtp", {"no_such_array"}), RunError);
}
