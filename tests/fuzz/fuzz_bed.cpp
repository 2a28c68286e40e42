// Fuzz harness: DEM bed and checkpoint files (DemSystem::load). Bad input must end in
// DemFileError.
#include "components/dem/engine/dem_system.hpp"
#include "tests/fuzz/fuzz_common.hpp"

TIDESURF_FUZZ_TARGET(bed) {
  using namespace tidesurf::dem;
  return tidesurf::fuzz::reads_or_rejects<DemFileError>(data, size, ".bed",
                                                        [](const std::string& p) { (void)DemSystem::load(p); });
}
