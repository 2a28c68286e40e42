// Spot checks of a response table: a few of its patches rerun live and set beside the table
// (study.resurfacing's `spot_checks`). A table read from a store or another run folder is
// otherwise taken on trust; a live rerun shows that this build on this machine gives the same
// result for the same inputs, and how one patch sits within its bin's spread.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "components/resurfacing/response_table.hpp"

namespace tidesurf {

/// The patches (indices into table.patches) to rerun: one from each of the `count` bins with
/// the highest mean resurfaced % (ties: more patches, then the lower bin index); within a
/// bin, the patch whose result is nearest the bin's mean (ties: the first in the table).
/// Fewer when fewer bins hold patches. With `runnable`, only the patches it accepts count (a
/// run can rerun only the patches of its own orientations): the most active bins holding one.
std::vector<std::size_t> spot_check_patches(const ResponseTable& table, std::size_t count,
                                            const std::function<bool(const ResponsePatch&)>& runnable = {});
/// The bin (row-major index into table.bins) of a patch, clamped into the grid as bin_response.
std::size_t response_bin(const BinTable& table, const ResponsePatch& patch);

/// One spot check: the table's patch, its bin, and the live rerun.
struct SpotCheck {
  ResponsePatch patch;       ///< as the table holds it
  BinStats bin;              ///< the bin the table puts it in
  bool ran = false;          ///< false: not rerun (`why_not` says why)
  std::string why_not;
  long live_moved = 0;
  double live_resurfaced_pct = 0;
  double live_wall_s = 0;
  bool same_inputs = true;   ///< the live unit's inputs key is the table patch's
};

/// The console line of a spot check.
std::string spot_check_line(const SpotCheck& s);
/// spot_checks.csv: one row per check, the table's and the live values side by side.
std::string spot_checks_csv(const std::vector<SpotCheck>& checks);

}  // namespace tidesurf
