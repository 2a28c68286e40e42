// Fuzz harness: the ephemeris vector-table readers (JPL Horizons text and CSV, chosen by the
// content). Bad input must end in EphemerisError naming file and line.
#include "components/ephemeris/vector_table.hpp"
#include "tests/fuzz/fuzz_common.hpp"

TIDESURF_FUZZ_TARGET(table) {
  using namespace tidesurf;
  const bool csv = size > 0 && data[0] != '*' && data[0] != 'J';
  return fuzz::reads_or_rejects<EphemerisError>(data, size, csv ? ".csv" : ".txt",
                                                [](const std::string& p) { (void)VectorTable::load(p, 0.0); });
}
