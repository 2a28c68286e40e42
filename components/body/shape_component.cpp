#include "components/body/shape_component.hpp"

#include <cmath>
#include <cstdio>

#include "components/body/mesh_check.hpp"
#include "components/body/mesh_io.hpp"
#include "framework/json.hpp"
#include "framework/registry.hpp"
#include "framework/units.hpp"

namespace tidesurf {

ComponentInfo ShapeComponent::info() {
  ComponentInfo i;
  i.type = "body.shape";
  i.summary = "The body's shape model (OBJ or PDS vertex/facet table), checked, with uniform-density mass properties.";
  i.description =
      "Reads Wavefront OBJ (`v`/`f`) or PDS-style tables (`v`/`f` lines, or counts then coordinates then facets; "
      "0- or 1-based indices detected and reported). CGAL checks the mesh: closed, manifold, consistently and "
      "outwardly oriented, no degenerate facets, one piece, no facets crossing; duplicate vertices are rejected unless `weld: true`. Volume, "
      "centre of mass and inertia come from signed tetrahedra; the mesh is moved into the principal-axis body "
      "frame (x smallest moment, z largest). Facets keep the file's order everywhere. Writes DIR/body.json.";
  auto& p = i.parameters;
  p.path("file", "", "Shape model file (OBJ or PDS table).").existing();
  p.real("unit", "m", "1 km", "Length unit of the file's coordinates (PDS and OBJ asteroid shapes are in km).").above(0);
  p.real("density", "kg/m^3", "2000 kg/m^3", "Uniform bulk density of the body.").above(0);
  p.boolean("weld", "false", "Merge duplicate vertices (same coordinates) instead of rejecting the mesh.");
  p.boolean("allow_pieces", "false",
            "Accept a mesh of several separate closed pieces (their volumes and masses add up) instead of rejecting it.");
  p.boolean("allow_self_intersection", "false",
            "Accept facets that cross other facets instead of rejecting the mesh (volume and inertia are then not "
            "a solid's).");
  p.choice("index_base", {"auto", "0", "1"}, "auto", "Facet index base of the file (auto: detected and reported).");
  i.outputs = {Port::writes(channels::body_model)};
  return i;
}

ShapeComponent::ShapeComponent(const Parameters& params, const RunContext& ctx) : Component(params, ctx) {}

void ShapeComponent::connect(Bus& bus) {
  signal_ = std::make_shared<ConstantSignal<BodyModelPtr>>(nullptr);
  bus.publish(channel(channels::body_model), name(), signal_);
  bus.set_origin(channel(channels::body_model).name, params_.string("file"));
}

void ShapeComponent::initialize(double) {
  MeshReadOptions read;
  read.length_scale = params_.real("unit");
  const std::string& base = params_.string("index_base");
  read.index_base = base == "auto" ? -1 : std::stoi(base);
  MeshCheckOptions check;
  check.weld_duplicates = params_.boolean("weld");
  check.allow_pieces = params_.boolean("allow_pieces");
  check.allow_self_intersection = params_.boolean("allow_self_intersection");
  try {
    TriangleMesh mesh = read_mesh(params_.string("file"), read);
    MeshCheckReport report = check_mesh(mesh, check);
    check_summary_ = report.summary() + "; " + mesh.index_base_note;
    body_ = std::make_shared<const BodyModel>(make_body_model(mesh, params_.real("density")));
  } catch (const MeshError& e) {
    params_.fail("file", e.what());
  }
  // Published empty at connect; set here, before any consumer initialises.
  signal_->set(body_);
  log(name() + ": " + check_summary_);
}

void ShapeComponent::finalize() {
  const BodyModel& b = *body_;
  Json j = Json::object();
  j["source"] = params_.string("file");
  j["vertices"] = b.mesh.vertices.size();
  j["facets"] = b.facet_count();
  j["volume_m3"] = b.volume;
  j["mass_kg"] = b.mass;
  j["density_kgpm3"] = b.density;
  j["equivalent_diameter_m"] = 2 * b.equivalent_radius();
  j["com_m"] = Json(std::vector<double>{b.com_input.x(), b.com_input.y(), b.com_input.z()});
  Json inertia = Json::array();
  Json rot = Json::array();
  for (int r = 0; r < 3; ++r) {
    inertia.push_back(Json(std::vector<double>{b.inertia(r, 0), b.inertia(r, 1), b.inertia(r, 2)}));
    rot.push_back(Json(std::vector<double>{b.rotation_input_to_body(r, 0), b.rotation_input_to_body(r, 1),
                                                b.rotation_input_to_body(r, 2)}));
  }
  j["inertia_kgm2"] = inertia;
  j["principal_axes"] = rot;
  j["principal_axes_note"] = "rotation matrix input -> body: r_body = R (r_input - com_m)";
  j["inertia_ratios"] = Json(std::vector<double>{1.0, b.inertia(1, 1) / b.inertia(0, 0), b.inertia(2, 2) / b.inertia(0, 0)});
  j["mesh_check"] = check_summary_;
  write_file_atomic(ctx_.out_dir + "/body.json", json_text(j));
}

std::vector<std::string> ShapeComponent::summary() const {
  if (!body_) return {};
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: %zu facets, volume %.6f km^3, equivalent diameter %.1f m, mass %.4g kg, B/A %.4f C/A %.4f",
                name().c_str(), body_->facet_count(), body_->volume * 1e-9, 2 * body_->equivalent_radius(), body_->mass,
                body_->inertia(1, 1) / body_->inertia(0, 0), body_->inertia(2, 2) / body_->inertia(0, 0));
  return {buf};
}

TIDESURF_REGISTER(ShapeComponent)

}  // namespace tidesurf
