#include "components/output/facets_csv_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "framework/registry.hpp"
#include "framework/output_file.hpp"

namespace tidesurf {

ComponentInfo FacetsCsvWriter::info() {
  ComponentInfo i;
  i.type = "output.facets_csv";
  i.summary = "One row per facet (input order): facet,cx_m,cy_m,cz_m,nx,ny,nz,area_m2,slope_deg and what else the run produced.";
  i.description =
      "Columns after the geometry follow output.vtk_surface's cell data (scalars only): slope_deg, "
      "potential_m2ps2, initial_slope_deg, max_slope_change_deg, time_of_max_change_s, min_slope_deg, "
      "max_slope_deg, lofting, expected_resurfacing_pct, slope_class, as far as produced. Centroids and normals "
      "are in the body frame.";
  i.parameters.string("file", "facets.csv", "Output file inside the run folder.");
  i.inputs = FacetColumnSource::ports();
  i.is_output = true;
  return i;
}

void FacetsCsvWriter::connect(Bus& bus) { source_.connect(bus, name(), *this); }

std::vector<std::string> FacetsCsvWriter::output_files() const { return {params_.string("file")}; }

void FacetsCsvWriter::finalize() {
  const BodyModel& b = source_.body();
  std::vector<FacetColumn> cols;
  // Scalars only (vectors are in the VTK file), with area first as in the documented header.
  for (auto& c : source_.columns(ctx_.t_start))
    if (c.components == 1) cols.push_back(std::move(c));
  std::string path = ctx_.out_dir + "/" + params_.string("file");
  std::ofstream f(path + ".tmp");
  if (!f) throw RunError("cannot write " + path);
  f << "facet,cx_m,cy_m,cz_m,nx,ny,nz";
  for (const auto& c : cols) f << ',' << c.name;
  f << '\n';
  char buf[64];
  for (size_t i = 0; i < b.facet_count(); ++i) {
    const Vec3& c = b.centroids[i];
    const Vec3& n = b.normals[i];
    f << i;
    for (double v : {c.x(), c.y(), c.z()}) {
      std::snprintf(buf, sizeof buf, ",%.9g", v);
      f << buf;
    }
    for (double v : {n.x(), n.y(), n.z()}) {
      std::snprintf(buf, sizeof buf, ",%.9f", v);
      f << buf;
    }
    for (const auto& col : cols) {
      std::snprintf(buf, sizeof buf, ",%.9g", col.values[i]);
      f << buf;
    }
    f << '\n';
  }
  commit_stream(f, path);
}

std::vector<std::string> FacetsCsvWriter::summary() const {
  return {"wrote " + ctx_.out_dir + "/" + params_.string("file")};
}

TIDESURF_REGISTER(FacetsCsvWriter)

}  // namespace tidesurf
