#include "components/output/vtk_surface_writer.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>
#include <filesystem>

#include "framework/pvd.hpp"
#include "framework/registry.hpp"
#include "framework/output_file.hpp"

namespace tidesurf {

void write_surface_vtp(const std::string& path, const BodyModel& body, const std::vector<FacetColumn>& columns) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(body.mesh.vertices.size()));
  for (size_t i = 0; i < body.mesh.vertices.size(); ++i) {
    const Vec3& v = body.mesh.vertices[i];
    points->SetPoint(static_cast<vtkIdType>(i), v.x(), v.y(), v.z());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& f : body.mesh.facets) {
    vtkIdType ids[3] = {f[0], f[1], f[2]};
    polys->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetPolys(polys);
  for (const auto& c : columns) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(c.name.c_str());
    a->SetNumberOfComponents(c.components);
    a->SetNumberOfTuples(static_cast<vtkIdType>(body.facet_count()));
    for (size_t i = 0; i < c.values.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), c.values[i]);
    poly->GetCellData()->AddArray(a);
  }
  std::string tmp = path + ".tmp.vtp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(poly);
  // Inline base64, not an appended section: Debian's ParaView 5.11 (VTK 9.2) cannot read that with
  // bookworm's expat 2.5.0-1+deb12u2 (examples/README.md, ParaView).
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) {
    std::filesystem::path t(tmp);
    std::error_code ec;
    std::filesystem::remove(t, ec);
    throw RunError("VTK could not write " + path + " (folder not writable, disk full or a file-size limit?)");
  }
  rename_into_place(tmp, path);
}

ComponentInfo VtkSurfaceWriter::info() {
  ComponentInfo i;
  i.type = "output.vtk_surface";
  i.summary = "The shape with per-facet cell data as VTK PolyData (DIR/surface.vtp), and a slope time series (slopes.pvd).";
  i.description =
      "Cell data, as far as the scenario produces them: area_m2, slope_deg (at the window start), gravity_mps2 "
      "(vector), potential_m2ps2, and over an encounter initial_slope_deg, max_slope_change_deg, "
      "time_of_max_change_s, min_slope_deg, max_slope_deg, lofting; after a study expected_resurfacing_pct and "
      "slope_class. Open surface.vtp in ParaView and colour by any of them; open slopes.pvd for the time series.";
  i.parameters.string("file", "surface.vtp", "Output file inside the run folder.");
  i.parameters.boolean("series", "false", "Also write slopes.pvd: slope and slope variation at every series step.");
  i.parameters.real("series_interval", "s", "0 s", "Time between series steps (0: every sync time).").at_least(0);
  i.inputs = FacetColumnSource::ports();
  i.is_output = true;
  return i;
}

VtkSurfaceWriter::VtkSurfaceWriter(const Parameters& params, const RunContext& ctx) : Component(params, ctx) {
  series_ = params.boolean("series");
  series_interval_ = params.real("series_interval");
}

std::vector<std::string> VtkSurfaceWriter::output_files() const {
  std::vector<std::string> files{params_.string("file")};
  if (series_) files.push_back("slopes.pvd");
  return files;
}

void VtkSurfaceWriter::connect(Bus& bus) {
  source_.connect(bus, name(), *this);
  if (series_ && !source_.has_slopes())
    params_.fail("series", "a slope series needs surface.slope; add a surface.acceleration component or set series: false");
}

void VtkSurfaceWriter::initialize(double t0) {
  next_step_ = t0;
  if (series_) {
    std::filesystem::create_directories(ctx_.out_dir + "/slopes");
    write_step(t0);
  }
}

void VtkSurfaceWriter::advance(double, double t_to) {
  if (series_) write_step(t_to);
}

void VtkSurfaceWriter::write_step(double t) {
  bool last = t >= ctx_.t_stop - 1e-9;
  if (t < next_step_ - 1e-9 && !last) return;
  next_step_ = t + series_interval_;
  char rel[64];
  std::snprintf(rel, sizeof rel, "slopes/slopes_%05zu.vtp", steps_.size());
  write_surface_vtp(ctx_.out_dir + "/" + rel, source_.body(), source_.slope_columns(t, ctx_.t_start));
  steps_.emplace_back(t, rel);
}

void VtkSurfaceWriter::finalize() {
  write_surface_vtp(ctx_.out_dir + "/" + params_.string("file"), source_.body(), source_.columns(ctx_.t_start));
  if (!series_) return;
  write_pvd_collection(ctx_.out_dir + "/slopes.pvd", steps_);
}

std::vector<std::string> VtkSurfaceWriter::summary() const {
  std::vector<std::string> out{"wrote " + ctx_.out_dir + "/" + params_.string("file")};
  if (series_) out.push_back("wrote " + ctx_.out_dir + "/slopes.pvd (" + std::to_string(steps_.size()) + " steps)");
  return out;
}

TIDESURF_REGISTER(VtkSurfaceWriter)

}  // namespace tidesurf
