#include "components/body/mesh_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tidesurf {

namespace {

struct Line {
  int number;                       // 1-based line in the file
  std::vector<std::string> tokens;  // whitespace-split, comment removed
};

// Read every non-empty line, strip CR (Itokawa's table has CRLF) and '#' comments.
std::vector<Line> read_lines(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw MeshError(path + ": is a folder, not a shape file; give the OBJ or PDS table inside it");
  std::ifstream in(path);
  if (!in) throw MeshError(path + ": cannot open shape file (check the path and permissions)");
  std::vector<Line> lines;
  std::string text;
  int number = 0;
  while (std::getline(in, text)) {
    ++number;
    const auto hash = text.find('#');
    if (hash != std::string::npos) text.erase(hash);
    std::istringstream ss(text);
    Line line{number, {}};
    std::string tok;
    while (ss >> tok) line.tokens.push_back(tok);
    if (!line.tokens.empty()) lines.push_back(std::move(line));
  }
  return lines;
}

std::string where(const std::string& path, int line) {
  return path + ":" + std::to_string(line) + ": ";
}

double parse_double(const std::string& tok, const std::string& path, int line) {
  std::string t = tok;
  std::replace(t.begin(), t.end(), 'D', 'E');  // Fortran-style exponents in old PDS tables
  std::replace(t.begin(), t.end(), 'd', 'e');
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end == t.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw MeshError(where(path, line) + "'" + tok + "' is not a finite number");
  return v;
}

long parse_index(const std::string& tok, const std::string& path, int line) {
  // OBJ facet corners may be "v", "v/vt", "v//vn" or "v/vt/vn": only the vertex part matters.
  const std::string t = tok.substr(0, tok.find('/'));
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(t.c_str(), &end, 10);
  if (t.empty() || *end != '\0' || errno == ERANGE)
    throw MeshError(where(path, line) + "'" + tok + "' is not a vertex index (an integer)");
  if (v < 0)
    throw MeshError(where(path, line) + "negative (relative) OBJ index '" + tok +
                    "' is not supported; write absolute indices");
  return v;
}

// Decide the index base from the smallest and largest raw index, then shift to 0-based.
void apply_index_base(TriangleMesh& mesh, const std::vector<std::array<long, 3>>& raw,
                      int forced) {
  long lo = 0, hi = 0;
  if (!raw.empty()) {
    lo = raw[0][0];
    hi = raw[0][0];
    for (const auto& f : raw)
      for (long i : f) {
        lo = std::min(lo, i);
        hi = std::max(hi, i);
      }
  }
  const long nv = static_cast<long>(mesh.vertices.size());
  int base;
  if (forced == 0 || forced == 1) {
    base = forced;
    mesh.index_base_note = "index base " + std::to_string(base) + " (forced by the caller)";
  } else if (forced != -1) {
    throw MeshError(mesh.source + ": index_base must be -1 (detect), 0 or 1, got " +
                    std::to_string(forced));
  } else if (lo == 0 && hi == nv) {
    throw MeshError(mesh.source + ": facet indices span 0.." + std::to_string(hi) + " with " +
                    std::to_string(nv) +
                    " vertices: neither 0-based nor 1-based fits; fix the file or force "
                    "index_base");
  } else if (lo == 0) {
    base = 0;
    mesh.index_base_note = "0-based indices detected (smallest facet index is 0)";
  } else if (hi == nv) {
    base = 1;
    mesh.index_base_note = "1-based indices detected (largest facet index equals the vertex "
                           "count " + std::to_string(nv) + ")";
  } else {
    // Some vertices unused at both ends: the OBJ/PDS convention is 1-based.
    base = 1;
    mesh.index_base_note = "index base ambiguous (indices " + std::to_string(lo) + ".." +
                           std::to_string(hi) + ", " + std::to_string(nv) +
                           " vertices); assumed 1-based (OBJ/PDS convention)";
  }
  mesh.index_base = base;
  mesh.facets.resize(raw.size());
  for (std::size_t f = 0; f < raw.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const long i = raw[f][k] - base;
      if (i < 0)
        throw MeshError(where(mesh.source, mesh.facet_lines[f]) + "vertex index " +
                        std::to_string(raw[f][k]) + " is below the index base " +
                        std::to_string(base));
      // Range against the vertex count is check_mesh()'s job; keep the value so it can report.
      mesh.facets[f][k] = static_cast<int>(std::min<long>(i, 2147483647L));
    }
}

Vec3 parse_vertex(const std::vector<std::string>& tok, std::size_t first, const std::string& path,
                  int line, double scale) {
  if (tok.size() < first + 3)
    throw MeshError(where(path, line) + "expected 3 coordinates, got " +
                    std::to_string(tok.size() - first));
  const Vec3 v = Vec3(parse_double(tok[first], path, line), parse_double(tok[first + 1], path, line),
                      parse_double(tok[first + 2], path, line)) *
                 scale;
  // Areas and volumes multiply three coordinates: beyond this they lose all precision long
  // before they overflow, and no small body is larger than the Sun (7e8 m).
  if (!(v.cwiseAbs().maxCoeff() <= kMaxVertexCoordinate_m)) {
    char m[200];
    std::snprintf(m, sizeof m, "vertex at (%.6g, %.6g, %.6g) m is farther than %.0e m from the origin on an axis; ",
                  v.x(), v.y(), v.z(), kMaxVertexCoordinate_m);
    throw MeshError(where(path, line) + m + "check the file's units (length_scale: metres per file unit)");
  }
  return v;
}

std::array<long, 3> parse_facet(const std::vector<std::string>& tok, std::size_t first,
                                const std::string& path, int line) {
  const std::size_t n = tok.size() - first;
  if (n != 3)
    throw MeshError(where(path, line) + "facet has " + std::to_string(n) +
                    " vertices; only triangles are supported (triangulate the mesh)");
  return {parse_index(tok[first], path, line), parse_index(tok[first + 1], path, line),
          parse_index(tok[first + 2], path, line)};
}

bool is_integer(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

void check_scale(double scale, const std::string& path) {
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw MeshError(path + ": length scale must be a positive finite number of metres per file "
                    "unit (1000 for km), got " + std::to_string(scale));
}

}  // namespace

std::string TriangleMesh::describe_facet(int f) const {
  std::string s = "facet " + std::to_string(f) + " (0-based, file order";
  if (f >= 0 && static_cast<std::size_t>(f) < facet_lines.size() && facet_lines[f] > 0)
    s += "; file line " + std::to_string(facet_lines[f]);
  return s + ")";
}

TriangleMesh read_mesh(const std::string& path, const MeshReadOptions& options) {
  check_scale(options.length_scale, path);
  const std::vector<Line> lines = read_lines(path);
  if (lines.empty()) throw MeshError(path + ": shape file is empty (no vertices, no facets)");
  TriangleMesh mesh;
  mesh.source = path;
  mesh.length_scale = options.length_scale;
  std::vector<std::array<long, 3>> raw;

  const auto& first = lines.front().tokens;
  if (first.size() == 2 && is_integer(first[0]) && is_integer(first[1])) {
    // "nv nf", then nv coordinate lines, then nf facet lines (Basilisk's Eros table).
    mesh.format = "counts";
    // Digits only, so strtol saturates at LONG_MAX at worst: counts beyond the file's lines
    // are refused before they are added (a count near LONG_MAX would overflow the sum).
    const long nv = std::strtol(first[0].c_str(), nullptr, 10);
    const long nf = std::strtol(first[1].c_str(), nullptr, 10);
    const long n_lines = static_cast<long>(lines.size());
    if (nv >= n_lines || nf >= n_lines || 1 + nv + nf != n_lines)
      throw MeshError(where(path, lines.front().number) + "header announces " + first[0] +
                      " vertices and " + first[1] + " facets (" +
                      (nv >= n_lines || nf >= n_lines ? "more than the file's" : std::to_string(1 + nv + nf)) +
                      " lines with the header) but the file has " + std::to_string(lines.size()) +
                      " non-empty lines");
    for (long i = 1; i <= nv; ++i) {
      const Line& l = lines[i];
      if (l.tokens.size() != 3)
        throw MeshError(where(path, l.number) + "expected 3 coordinates of vertex " +
                        std::to_string(i - 1) + " (0-based), got " +
                        std::to_string(l.tokens.size()) + " fields");
      mesh.vertices.push_back(parse_vertex(l.tokens, 0, path, l.number, options.length_scale));
    }
    for (long i = 1 + nv; i < 1 + nv + nf; ++i) {
      const Line& l = lines[i];
      raw.push_back(parse_facet(l.tokens, 0, path, l.number));
      mesh.facet_lines.push_back(l.number);
    }
  } else {
    mesh.format = "obj/vf";
    for (const Line& l : lines) {
      const std::string& key = l.tokens[0];
      if (key == "v") {
        mesh.vertices.push_back(parse_vertex(l.tokens, 1, path, l.number, options.length_scale));
      } else if (key == "f") {
        raw.push_back(parse_facet(l.tokens, 1, path, l.number));
        mesh.facet_lines.push_back(l.number);
      } else if (key == "vn" || key == "vt" || key == "vp" || key == "o" || key == "g" ||
                 key == "s" || key == "usemtl" || key == "mtllib") {
        continue;  // normals, texture coordinates, groups, materials: not shape
      } else {
        throw MeshError(where(path, l.number) + "unknown keyword '" + key +
                        "' (expected v or f lines, or a first line 'nv nf')");
      }
    }
  }
  if (mesh.vertices.empty() || raw.empty())
    throw MeshError(path + ": shape file has " + std::to_string(mesh.vertices.size()) +
                    " vertices and " + std::to_string(raw.size()) +
                    " facets; a closed triangle mesh needs at least 4 of each");
  apply_index_base(mesh, raw, options.index_base);
  return mesh;
}

namespace {
/// A TetGen .node or .face file: its lines and the record count its header announces (checked
/// against the lines there are). `what` is "node" or "face".
std::vector<Line> read_tetgen_table(const std::string& path, const std::string& what, long& count) {
  std::vector<Line> lines = read_lines(path);
  if (lines.empty()) throw MeshError(path + ": empty TetGen " + what + " file");
  count = std::strtol(lines[0].tokens[0].c_str(), nullptr, 10);
  if (count <= 0 || static_cast<long>(lines.size()) < 1 + count)
    throw MeshError(where(path, lines[0].number) + "header announces " + lines[0].tokens[0] + " " + what +
                    "s but the file has " + std::to_string(lines.size() - 1) + " " + what + " lines");
  return lines;
}
}  // namespace

TriangleMesh read_tetgen(const std::string& node_path, const std::string& face_path,
                         double length_scale) {
  check_scale(length_scale, node_path);
  TriangleMesh mesh;
  mesh.source = face_path;
  mesh.format = "tetgen";
  mesh.length_scale = length_scale;

  long nv = 0, nf = 0;
  const std::vector<Line> nodes = read_tetgen_table(node_path, "node", nv);
  long node_base = -1;
  for (long i = 1; i <= nv; ++i) {
    const Line& l = nodes[i];
    const long idx = parse_index(l.tokens[0], node_path, l.number);
    if (node_base < 0) node_base = idx;
    if (idx != node_base + i - 1)
      throw MeshError(where(node_path, l.number) + "node index " + l.tokens[0] +
                      " out of sequence (expected " + std::to_string(node_base + i - 1) + ")");
    mesh.vertices.push_back(parse_vertex(l.tokens, 1, node_path, l.number, length_scale));
  }

  const std::vector<Line> faces = read_tetgen_table(face_path, "face", nf);
  std::vector<std::array<long, 3>> raw;
  for (long i = 1; i <= nf; ++i) {
    const Line& l = faces[i];
    if (l.tokens.size() < 4)
      throw MeshError(where(face_path, l.number) + "expected 'index a b c [marker]'");
    raw.push_back({parse_index(l.tokens[1], face_path, l.number),
                   parse_index(l.tokens[2], face_path, l.number),
                   parse_index(l.tokens[3], face_path, l.number)});
    mesh.facet_lines.push_back(l.number);
  }
  apply_index_base(mesh, raw, static_cast<int>(node_base));  // faces use the nodes' base
  mesh.index_base_note = "index base " + std::to_string(node_base) + " (first node index)";
  return mesh;
}

}  // namespace tidesurf
