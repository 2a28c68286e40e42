// Shape readers: every accepted layout gives the same cube, index bases are detected and
// stated, and malformed lines are reported with file and line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "components/body/mesh_check.hpp"
#include "components/body/mesh_io.hpp"

using namespace tidesurf;
using ::testing::HasSubstr;

namespace {

const std::string kShapes = std::string(TIDESURF_TEST_DATA) + "/shapes/";

// The facets every cube file in tests/data/shapes holds (0-based, as in esa_cube.face).
const std::vector<std::array<int, 3>> kCubeFacets = {
    {1, 3, 2}, {0, 3, 1}, {0, 1, 5}, {0, 5, 4}, {0, 7, 3}, {0, 4, 7},
    {1, 2, 6}, {1, 6, 5}, {2, 3, 6}, {3, 7, 6}, {4, 5, 6}, {4, 6, 7}};

void expect_unit_cube(const TriangleMesh& m, double scale) {
  ASSERT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.facets, kCubeFacets);
  EXPECT_EQ(m.vertices[0], Vec3(-1, -1, -1) * scale);
  EXPECT_EQ(m.vertices[6], Vec3(1, 1, 1) * scale);
}

/// A cube fixture read at `scale` metres per file unit, checked to be the unit cube.
TriangleMesh read_cube(const std::string& file, double scale) {
  MeshReadOptions opt;
  opt.length_scale = scale;
  TriangleMesh m = read_mesh(kShapes + file, opt);
  expect_unit_cube(m, scale);
  return m;
}

std::string read_error(const std::string& file, MeshReadOptions opt = {}) {
  try {
    read_mesh(kShapes + file, opt);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(MeshIo, CountsLayoutOneBased) {
  const TriangleMesh m = read_mesh(kShapes + "formats/cube_counts.txt");
  expect_unit_cube(m, 1000.0);  // km is the default unit
  EXPECT_EQ(m.format, "counts");
  EXPECT_EQ(m.index_base, 1);
  EXPECT_THAT(m.index_base_note, HasSubstr("1-based indices detected"));
}

TEST(MeshIo, PdsTableZeroBasedWithCrlf) {
  const TriangleMesh m = read_cube("formats/cube_0based_crlf.tab", 1.0);
  EXPECT_EQ(m.index_base, 0);
  EXPECT_THAT(m.index_base_note, HasSubstr("0-based indices detected"));
}

TEST(MeshIo, ObjSlashFormsCommentsAndIgnoredKeywords) {
  const TriangleMesh m = read_cube("formats/cube_slashes.obj", 2.5);
  EXPECT_EQ(m.index_base, 1);
  // Facets keep file order and remember their line: 3 header lines, 8 v, vt, vn, s.
  EXPECT_EQ(m.facet_lines.front(), 15);
  EXPECT_EQ(m.describe_facet(2), "facet 2 (0-based, file order; file line 17)");
}

TEST(MeshIo, ForcedIndexBase) {
  MeshReadOptions opt;
  opt.index_base = 0;  // wrong on purpose: a 1-based file read as 0-based shifts every index
  const TriangleMesh m = read_mesh(kShapes + "formats/cube_counts.txt", opt);
  EXPECT_EQ(m.facets[0], (std::array<int, 3>{2, 4, 3}));
  EXPECT_THAT(m.index_base_note, HasSubstr("forced"));
}

TEST(MeshIo, ApophisObj) {
  const TriangleMesh m = read_mesh(kShapes + "apophis_brozovic2018.obj");
  EXPECT_EQ(m.vertices.size(), 2000u);
  EXPECT_EQ(m.facets.size(), 3996u);
  EXPECT_EQ(m.index_base, 1);
}

TEST(MeshIo, ErrorsNameFileAndLine) {
  EXPECT_THAT(read_error("formats/bad_number.obj"),
              HasSubstr("formats/bad_number.obj:2: 'x' is not a finite number"));
  EXPECT_THAT(read_error("formats/quad.obj"),
              HasSubstr("formats/quad.obj:5: facet has 4 vertices; only triangles are supported"));
  EXPECT_THAT(read_error("does_not_exist.obj"), HasSubstr("does_not_exist.obj: cannot open"));
  MeshReadOptions bad_scale;
  bad_scale.length_scale = -1.0;
  EXPECT_THAT(read_error("formats/cube_counts.txt", bad_scale),
              HasSubstr("length scale must be a positive finite number"));
}

TEST(MeshIo, CoordinatesBeyondAnySmallBodyAreRefusedAtTheirLine) {
  // Before: 'v 1e300 1 1' passed the reader and the exact mesh checks, and the polyhedron field
  // then found an overflowed (zero) facet area: exit 1 far from the cause.
  const std::string path = ::testing::TempDir() + "/tidesurf_mesh_1e300.obj";
  {
    std::ofstream f(path);
    f << "v -1 -1 -1\nv 1e300 -1 -1\nv 1 1 -1\nv -1 1 -1\nf 1 2 3\nf 1 3 4\n";
  }
  MeshReadOptions metres;
  metres.length_scale = 1.0;
  try {
    read_mesh(path, metres);
    ADD_FAILURE() << "a 1e300 m coordinate was accepted";
  } catch (const MeshError& e) {
    EXPECT_THAT(e.what(), HasSubstr("tidesurf_mesh_1e300.obj:2: vertex at (1e+300, -1, -1) m is farther than"));
    EXPECT_THAT(e.what(), HasSubstr("length_scale"));
  }
  // The limit applies after the scale: the unit cube in units of 1e9 m passes, 1e11 m does not.
  MeshReadOptions big;
  big.length_scale = 1e9;
  EXPECT_EQ(read_error("formats/cube_counts.txt", big), "no error");
  big.length_scale = 1e11;
  EXPECT_THAT(read_error("formats/cube_counts.txt", big), HasSubstr("farther than 1e+10 m"));
}

TEST(MeshIo, CountsBeyondTheFileAreRefusedWithoutOverflow) {
  // Found by the libFuzzer run of bench/fuzz.md (fuzz_mesh, UBSan): a facet count near LONG_MAX
  // overflowed 1 + nv + nf (signed overflow, undefined) before the comparison with the lines.
  const std::string path = ::testing::TempDir() + "/tidesurf_mesh_huge_count.txt";
  {
    std::ofstream f(path);
    f << "3 100000000000000000000000000\n0 0 0\n1 0 0\n0 1 0\n1 2 3\n";
  }
  try {
    read_mesh(path, MeshReadOptions{});
    ADD_FAILURE() << "a count of 1e26 facets was accepted";
  } catch (const MeshError& e) {
    EXPECT_THAT(e.what(), HasSubstr("tidesurf_mesh_huge_count.txt:1: header announces 3 vertices and 100000000000000000000000000 facets (more than the file's"));
  }
}

TEST(MeshIo, AVertexIndexBeyondTheIntRangeIsReportedWithoutOverflow) {
  // Found by the libFuzzer run of 12-21 (fuzz_mesh, UBSan): an OBJ index of 7888888888888 is
  // kept as INT_MAX for the range check, whose message then added the index base (signed
  // overflow, undefined).
  const std::string path = ::testing::TempDir() + "/tidesurf_mesh_huge_index.obj";
  {
    std::ofstream f(path);
    f << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 7888888888888\n";
  }
  try {
    TriangleMesh m = read_mesh(path, MeshReadOptions{});
    check_mesh(m);
    ADD_FAILURE() << "an index of 7888888888888 with 4 vertices was accepted";
  } catch (const MeshError& e) {
    EXPECT_THAT(e.what(), HasSubstr("references vertex 2147483648 or more (1-based as in the file) but there are 4 vertices"));
  }
}

TEST(MeshIo, TetgenNodeFace) {
  const std::string g = std::string(TIDESURF_TEST_DATA) + "/gravity/";
  const TriangleMesh m = read_tetgen(g + "esa_cube.node", g + "esa_cube.face");
  expect_unit_cube(m, 1.0);
  EXPECT_EQ(m.index_base, 0);
}
