// All CGAL use of the body family lives in this file (its headers are slow to compile).
#include "components/body/mesh_check.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>

namespace tidesurf {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

Point to_point(const Vec3& v) { return Point(v.x(), v.y(), v.z()); }

std::string edge_name(int a, int b) {
  return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ") (0-based vertex indices)";
}

void check_indices(const TriangleMesh& m) {
  const int nv = static_cast<int>(m.vertices.size());
  for (std::size_t f = 0; f < m.facets.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = m.facets[f][k];
      if (i < 0 || i >= nv)
        throw MeshError(m.source + ": " + m.describe_facet(static_cast<int>(f)) +
                        " references vertex " + std::to_string(static_cast<long long>(i) + m.index_base) +
                        (i == std::numeric_limits<int>::max() ? " or more" : "") + " (" +
                        std::to_string(m.index_base) + "-based as in the file) but there are " +
                        std::to_string(nv) + " vertices; valid indices are " +
                        std::to_string(m.index_base) + ".." +
                        std::to_string(nv - 1 + m.index_base));
    }
}

void check_degenerate(const TriangleMesh& m) {
  for (std::size_t f = 0; f < m.facets.size(); ++f) {
    const auto& t = m.facets[f];
    const std::string where = m.source + ": " + m.describe_facet(static_cast<int>(f));
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
      throw MeshError(where + " is degenerate: it repeats a vertex (" + std::to_string(t[0]) +
                      ", " + std::to_string(t[1]) + ", " + std::to_string(t[2]) +
                      ", 0-based); every facet needs 3 distinct vertices");
    // Exact predicate: zero area means exactly collinear corners, no tolerance to argue about.
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    if (CGAL::collinear(to_point(a), to_point(b), to_point(c))) {
      std::ostringstream s;
      s << where << " is degenerate: zero area (its corners " << t[0] << ", " << t[1] << ", "
        << t[2] << " are collinear); remove or repair it";
      throw MeshError(s.str());
    }
  }
}

struct VecKey {
  double x, y, z;
  bool operator<(const VecKey& o) const {
    return x < o.x || (x == o.x && (y < o.y || (y == o.y && z < o.z)));
  }
};

// Returns the count of duplicated vertices; welds (remap + compact) when asked, else throws.
int handle_duplicates(TriangleMesh& m, bool weld, int& unreferenced) {
  const int nv = static_cast<int>(m.vertices.size());
  std::vector<int> first_of(nv);
  std::map<VecKey, int> seen;
  int duplicates = 0, first_dup = -1;
  for (int i = 0; i < nv; ++i) {
    const Vec3& v = m.vertices[i];
    auto [it, inserted] = seen.emplace(VecKey{v.x(), v.y(), v.z()}, i);
    first_of[i] = it->second;
    if (!inserted) {
      ++duplicates;
      if (first_dup < 0) first_dup = i;
    }
  }
  std::vector<char> used(nv, 0);
  for (const auto& t : m.facets)
    for (int i : t) used[i] = 1;
  unreferenced = static_cast<int>(std::count(used.begin(), used.end(), 0));
  if (duplicates == 0) return 0;
  if (!weld)
    throw MeshError(m.source + ": vertex " + std::to_string(first_dup) +
                    " (0-based) has the same coordinates as vertex " +
                    std::to_string(first_of[first_dup]) + "; " + std::to_string(duplicates) +
                    " duplicated vertices in all. Weld them (weld: true in body.shape) or fix the "
                    "file");
  // Weld onto the first occurrence, then keep only referenced vertices (in their order).
  std::vector<char> keep(nv, 0);
  for (auto& t : m.facets)
    for (int& i : t) {
      i = first_of[i];
      keep[i] = 1;
    }
  std::vector<int> new_index(nv, -1);
  std::vector<Vec3> verts;
  for (int i = 0; i < nv; ++i)
    if (keep[i]) {
      new_index[i] = static_cast<int>(verts.size());
      verts.push_back(m.vertices[i]);
    }
  for (auto& t : m.facets)
    for (int& i : t) i = new_index[i];
  m.vertices = std::move(verts);
  return duplicates;
}

struct EdgeUse {
  int count = 0;
  int facet[2] = {-1, -1};
  bool forward[2] = {false, false};  // stored as (min, max) -> facet traverses min->max
};

std::uint64_t edge_key(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

// Edge manifoldness, closedness and consistent orientation; returns the edge count.
int check_edges(const TriangleMesh& m) {
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  edges.reserve(m.facets.size() * 2);
  for (std::size_t f = 0; f < m.facets.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.facets[f][k], b = m.facets[f][(k + 1) % 3];
      EdgeUse& e = edges[edge_key(a, b)];
      if (e.count < 2) {
        e.facet[e.count] = static_cast<int>(f);
        e.forward[e.count] = a < b;
      }
      ++e.count;
      if (e.count == 3)
        throw MeshError(m.source + ": non-manifold " + edge_name(a, b) + ": shared by " +
                        m.describe_facet(e.facet[0]) + ", " + m.describe_facet(e.facet[1]) +
                        " and " + m.describe_facet(static_cast<int>(f)) +
                        "; every edge must be shared by exactly two facets");
    }
  // Open: the first facet (file order) with an edge used once.
  for (std::size_t f = 0; f < m.facets.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.facets[f][k], b = m.facets[f][(k + 1) % 3];
      if (edges[edge_key(a, b)].count == 1)
        throw MeshError(m.source + ": mesh is not closed: " + edge_name(a, b) + " of " +
                        m.describe_facet(static_cast<int>(f)) +
                        " is a boundary edge (used by one facet only); a closed surface shares "
                        "every edge between two facets");
    }
  // Orientation: the two facets of an edge must traverse it in opposite directions. Blame the
  // facet with the most conflicting edges (a single flipped facet conflicts with all three
  // neighbours, each neighbour only with it), lowest index on ties.
  std::vector<int> conflicts(m.facets.size(), 0);
  for (const auto& kv : edges) {
    const EdgeUse& e = kv.second;
    if (e.forward[0] == e.forward[1]) {
      ++conflicts[e.facet[0]];
      ++conflicts[e.facet[1]];
    }
  }
  const auto worst = std::max_element(conflicts.begin(), conflicts.end());
  if (worst != conflicts.end() && *worst > 0) {
    const int f = static_cast<int>(worst - conflicts.begin());
    for (int k = 0; k < 3; ++k) {
      const int a = m.facets[f][k], b = m.facets[f][(k + 1) % 3];
      const EdgeUse& e = edges[edge_key(a, b)];
      if (e.forward[0] != e.forward[1]) continue;
      const int other = e.facet[0] == f ? e.facet[1] : e.facet[0];
      throw MeshError(m.source + ": inconsistent orientation: " + m.describe_facet(f) +
                      " traverses " + edge_name(a, b) + " in the same direction as its neighbour " +
                      m.describe_facet(other) + " (" + std::to_string(*worst) +
                      " of its edges conflict); reverse its vertex order");
    }
  }
  return static_cast<int>(edges.size());
}

// Vertex manifoldness: the facets around each vertex must form one fan (no pinch points).
void check_vertex_fans(const TriangleMesh& m) {
  const int nv = static_cast<int>(m.vertices.size());
  // For vertex v in facet (v, a, b), the link edge a -> b; edge manifoldness + orientation make
  // each link a set of disjoint cycles, and a manifold vertex has exactly one.
  std::vector<std::vector<std::pair<int, int>>> link(nv);
  for (const auto& t : m.facets)
    for (int k = 0; k < 3; ++k) link[t[k]].emplace_back(t[(k + 1) % 3], t[(k + 2) % 3]);
  for (int v = 0; v < nv; ++v) {
    auto& l = link[v];
    if (l.empty()) continue;
    std::sort(l.begin(), l.end());
    std::size_t steps = 0;
    int at = l[0].first;
    do {
      const auto it = std::lower_bound(l.begin(), l.end(), std::make_pair(at, -1));
      if (it == l.end() || it->first != at) break;  // cannot happen after check_edges()
      at = it->second;
      ++steps;
    } while (at != l[0].first && steps <= l.size());
    if (steps != l.size())
      throw MeshError(m.source + ": non-manifold vertex " + std::to_string(v) +
                      " (0-based): its " + std::to_string(l.size()) +
                      " facets form more than one fan (a pinch point, e.g. two parts touching "
                      "at a vertex); separate or merge the parts");
  }
}

}  // namespace

std::string MeshCheckReport::summary() const {
  std::ostringstream s;
  s << vertices << " vertices, " << facets << " facets, " << edges << " edges, Euler "
    << euler_characteristic << ", signed volume " << signed_volume << " m^3";
  if (duplicate_vertices > 0)
    s << ", " << duplicate_vertices << " duplicated vertices " << (welded ? "welded" : "found");
  if (pieces > 1) s << ", " << pieces << " separate pieces";
  if (unreferenced_vertices > 0)
    s << ", " << unreferenced_vertices << " unreferenced vertices"
      << (welded ? " dropped" : "");
  return s.str();
}

MeshCheckReport check_mesh(TriangleMesh& mesh, const MeshCheckOptions& options) {
  MeshCheckReport r;
  if (mesh.facets.size() < 4 || mesh.vertices.size() < 4)
    throw MeshError(mesh.source + ": " + std::to_string(mesh.vertices.size()) + " vertices and " +
                    std::to_string(mesh.facets.size()) +
                    " facets; a closed triangle mesh needs at least 4 of each");
  check_indices(mesh);
  r.duplicate_vertices =
      handle_duplicates(mesh, options.weld_duplicates, r.unreferenced_vertices);
  r.welded = r.duplicate_vertices > 0;
  check_degenerate(mesh);  // after welding: a weld can collapse a facet
  r.edges = check_edges(mesh);
  check_vertex_fans(mesh);

  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> vi;
  vi.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) vi.push_back(sm.add_vertex(to_point(v)));
  for (std::size_t f = 0; f < mesh.facets.size(); ++f) {
    const auto& t = mesh.facets[f];
    if (sm.add_face(vi[t[0]], vi[t[1]], vi[t[2]]) == SurfaceMesh::null_face())
      throw MeshError(mesh.source + ": CGAL could not add " +
                      mesh.describe_facet(static_cast<int>(f)) + " (non-manifold connectivity)");
  }
  if (!CGAL::is_closed(sm))
    throw MeshError(mesh.source + ": CGAL reports the mesh is not closed");
  // Two closed pieces pass every local check above; together they are not one body unless the
  // user says so, and overlapping ones count the shared volume twice.
  {
    auto piece = sm.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:piece", 0).first;
    r.pieces = static_cast<int>(CGAL::Polygon_mesh_processing::connected_components(sm, piece));
    if (r.pieces > 1 && !options.allow_pieces)
      throw MeshError(mesh.source + ": the mesh has " + std::to_string(r.pieces) +
                      " separate closed pieces; a body is one piece (their volumes and masses would add up). "
                      "Set allow_pieces: true in body.shape if you mean several pieces");
  }
  if (!options.allow_self_intersection) {
    std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> crossing;
    CGAL::Polygon_mesh_processing::self_intersections(sm, std::back_inserter(crossing));
    if (!crossing.empty())
      throw MeshError(mesh.source + ": " + mesh.describe_facet(static_cast<int>(crossing.front().first)) +
                      " intersects " + mesh.describe_facet(static_cast<int>(crossing.front().second)) + "; " +
                      std::to_string(crossing.size()) +
                      " intersecting facet pairs in all (overlapping pieces count their shared volume twice). "
                      "Fix the mesh, or set allow_self_intersection: true in body.shape");
  }
  r.signed_volume = CGAL::Polygon_mesh_processing::volume(sm);
  if (!(r.signed_volume > 0.0))
    throw MeshError(mesh.source + ": mesh is oriented inward (signed volume " +
                    std::to_string(r.signed_volume) +
                    " m^3 <= 0): facets must be counter-clockwise seen from outside (right-hand "
                    "normal pointing out); reverse every facet's vertex order");
  r.vertices = static_cast<int>(mesh.vertices.size());
  r.facets = static_cast<int>(mesh.facets.size());
  const int unused_now = r.welded ? 0 : r.unreferenced_vertices;
  r.euler_characteristic = (r.vertices - unused_now) - r.edges + r.facets;
  return r;
}

}  // namespace tidesurf
