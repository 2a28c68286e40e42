// Shape input: triangle meshes from Wavefront OBJ, PDS-style vertex/facet tables and the TetGen
// node/face pair used by the gravity fixtures. Readers only parse; validity (closed, manifold,
// outward, ...) is checked separately by check_mesh() in mesh_check.hpp.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/math.hpp"

namespace tidesurf {

/// A shape file that cannot be read or a mesh that fails validation. The message names the file
/// (and line or first offending facet/edge) and says what would be valid.
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct TriangleMesh {
  std::vector<Vec3> vertices;                 ///< m (already multiplied by the length scale)
  std::vector<std::array<int, 3>> facets;     ///< 0-based vertex indices, file order
  std::string source;                         ///< file path (or a label for in-memory meshes)
  int index_base = 0;                         ///< index base found in (or forced for) the file
  std::string index_base_note;                ///< how the base was decided, for logs/manifests
  std::string format;                         ///< "obj/vf", "counts", "tetgen", "memory"
  double length_scale = 1.0;                  ///< metres per file length unit that was applied
  std::vector<int> facet_lines;               ///< 1-based file line of each facet (0 if none)

  /// "facet 12 (0-based, file order; file line 2015)" for error messages.
  std::string describe_facet(int f) const;
};

/// The largest |coordinate| a shape file may give, after length_scale (m); see parse_vertex.
constexpr double kMaxVertexCoordinate_m = 1e10;

struct MeshReadOptions {
  /// Metres per file length unit; 1000 because PDS/OBJ asteroid shapes are in km.
  double length_scale = 1000.0;
  /// -1: detect (0 if any index is 0; 1 if the largest index equals the vertex count); 0 or 1
  /// to force.
  int index_base = -1;
};

/// Read an OBJ or PDS-style table (`v`/`f` lines, or "nv nf" then coordinates then facets).
/// Throws MeshError naming the file and line on any malformed input.
TriangleMesh read_mesh(const std::string& path, const MeshReadOptions& options = {});

/// Read a TetGen .node/.face pair (first index of each file gives its base).
TriangleMesh read_tetgen(const std::string& node_path, const std::string& face_path,
                         double length_scale = 1.0);

}  // namespace tidesurf
