// Mass properties of a homogeneous polyhedron (exact, from signed tetrahedra) and the body
// model every other family uses: the mesh moved into the principal-axis body frame of
// docs/design.md (origin at the centre of mass, x = smallest moment, z = largest, right-handed) with
// its per-facet geometry cached once.
#pragma once

#include <string>

#include "components/body/mesh_check.hpp"
#include "components/body/mesh_io.hpp"
#include "framework/math.hpp"

namespace tidesurf {

struct MassProperties {
  double volume = 0.0;              ///< m^3
  double mass = 0.0;                ///< kg
  Vec3 center_of_mass = Vec3::Zero();  ///< input frame, m
  Mat3 inertia = Mat3::Zero();      ///< about the COM, input-frame axes, kg m^2
  Vec3 principal_moments = Vec3::Zero();  ///< ascending A <= B <= C, kg m^2
  /// Rows are the principal axes (x, y, z body) in input coordinates, det = +1:
  /// r_body = rotation_input_to_body * (r_input - center_of_mass).
  Mat3 rotation_input_to_body = Mat3::Identity();
};

/// Exact volume, centre of mass and inertia of a closed outward mesh at uniform `density`
/// (kg/m^3). The mesh should have passed check_mesh().
MassProperties compute_mass_properties(const TriangleMesh& mesh, double density);

struct BodyModel {
  TriangleMesh mesh;                 ///< body frame (m), facets in file order
  double density = 0.0;              ///< kg/m^3
  double mass = 0.0;                 ///< kg
  double volume = 0.0;               ///< m^3
  Mat3 inertia = Mat3::Zero();       ///< body frame: diag(A, B, C), A <= B <= C, kg m^2
  Mat3 rotation_input_to_body = Mat3::Identity();
  Vec3 com_input = Vec3::Zero();     ///< centre of mass in the input frame, m
  FacetField<Vec3> centroids;        ///< body frame, m
  FacetField<Vec3> normals;          ///< outward unit normals, body frame
  FacetField<double> areas;          ///< m^2

  double equivalent_radius() const;  ///< radius of the sphere of equal volume, m
  Vec3 input_to_body(const Vec3& r_input) const;
  std::size_t facet_count() const { return mesh.facets.size(); }
};

/// Build the body model from a validated mesh in any frame.
BodyModel make_body_model(const TriangleMesh& mesh, double density);

/// Read, check (optionally weld) and build in one call; `report` receives the check summary.
BodyModel load_body_model(const std::string& path, double density,
                          const MeshReadOptions& read = {}, const MeshCheckOptions& check = {},
                          MeshCheckReport* report = nullptr);

/// Per-facet centroid, outward unit normal and area of any mesh (cached by BodyModel).
void facet_geometry(const TriangleMesh& mesh, FacetField<Vec3>& centroids,
                    FacetField<Vec3>& normals, FacetField<double>& areas);

}  // namespace tidesurf
