// Fuzz harness: the OBJ and vertex/facet ("nv nf") shape readers and the mesh checks behind
// body.shape. Bad input must end in MeshError naming file and line.
#include "components/body/mesh_check.hpp"
#include "components/body/mesh_io.hpp"
#include "tests/fuzz/fuzz_common.hpp"

TIDESURF_FUZZ_TARGET(mesh) {
  using namespace tidesurf;
  std::string path = fuzz::as_file(data, size, ".obj");
  try {
    TriangleMesh mesh = read_mesh(path);
    if (mesh.facets.size() <= 5000) {
      MeshCheckOptions opt;
      opt.weld_duplicates = size % 2 == 0;
      check_mesh(mesh, opt);
    }
  } catch (const MeshError&) {
  }
  return 0;
}
