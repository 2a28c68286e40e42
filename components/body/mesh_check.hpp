// Mesh validation: a shape is accepted only if it is a closed, edge- and vertex-manifold,
// consistently and outward oriented triangle mesh without degenerate facets, out-of-range
// indices or duplicated vertices (which can instead be welded on request). Every failure throws
// MeshError naming the file and the first offending facet or edge (0-based, file order).
#pragma once

#include <string>
#include <vector>

#include "components/body/mesh_io.hpp"

namespace tidesurf {

struct MeshCheckOptions {
  /// Weld vertices with identical coordinates (remapping facets, facet order kept) and drop the
  /// vertices no facet uses, instead of rejecting the mesh.
  bool weld_duplicates = false;
  /// Accept facets that cross other facets (the volume and inertia are then not a solid's).
  bool allow_self_intersection = false;
  /// Accept several separate closed pieces (their volumes and masses add up).
  bool allow_pieces = false;
};

struct MeshCheckReport {
  int vertices = 0;               ///< after welding
  int facets = 0;
  int edges = 0;
  int euler_characteristic = 0;   ///< V - E + F (2 for a sphere-like body)
  int duplicate_vertices = 0;     ///< vertices equal to an earlier one (as read)
  int unreferenced_vertices = 0;  ///< vertices no facet uses (as read; dropped when welding)
  bool welded = false;
  int pieces = 1;                 ///< connected components (facets joined by shared edges)
  double signed_volume = 0.0;     ///< m^3 (CGAL), > 0 for an outward mesh
  std::string summary() const;
};

/// Validate `mesh` in place (it is only modified when welding). Throws MeshError on failure.
MeshCheckReport check_mesh(TriangleMesh& mesh, const MeshCheckOptions& options = {});

}  // namespace tidesurf
