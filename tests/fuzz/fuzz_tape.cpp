// Fuzz harness: the binary tape reader the DEM patches use. Bad input must end in TapeError.
#include "components/surface/tape_format.hpp"
#include "tests/fuzz/fuzz_common.hpp"

TIDESURF_FUZZ_TARGET(tape) {
  using namespace tidesurf;
  std::string path = fuzz::as_file(data, size, ".bin");
  try {
    Tape t = Tape::read(path);
    (void)t;
  } catch (const TapeError&) {
  }
  return 0;
}
