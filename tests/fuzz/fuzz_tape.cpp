// Fuzz harness: the binary tape reader the DEM patches use. Bad input must end in TapeError.
#include "components/surface/tape_format.hpp"
#include "tests/fuzz/fuzz_common.hpp"

TIDESURF_FUZZ_TARGET(tape) {
  using namespace tidesurf;
  return fuzz::reads_or_rejects<TapeError>(data, size, ".bin", [](const std::string& p) { (void)Tape::read(p); });
}
