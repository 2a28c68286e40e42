// Fuzz harness: DEM bed and checkpoint files (DemSystem::load). Bad input must end in
// DemFileError.
#include "components/dem/engine/dem_system.hpp"
#include "tests/fuzz/fuzz_common.hpp"

TIDESURF_FUZZ_TARGET(bed) {
  using namespace tidesurf;
  using namespace tidesurf::dem;
  std::string path = fuzz::as_file(data, size, ".bed");
  try {
    DemSystem s = DemSystem::load(path);
    (void)s;
  } catch (const DemFileError&) {
  }
  return 0;
}
