// The response table: the DEM's answer to a slope history, sampled once over the plane of
// (initial slope, slope variation) from the pooled facets of every orientation of a study, and
// shared by all of them (the seed maps every orientation "onto the statistically averaged plot":
// the DEM response to a history does not depend on which orientation it came from).
//
// On disk, DIR/response/: patches.csv (one row per patch), bins.csv (per bin: count, mean,
// std, standard error) and response.json (provenance: the DEM parameters and their digest, the
// protocol, engine revision, date, command line). A table is addressed by its DEM digest: a
// digest of the DEM parameters' values in SI (every parameter of declare_patch_parameters but
// the operational ones, which do not change a result: cache_dir, threads, checkpoint_minutes,
// snapshot_interval). A table of another digest is refused, naming the parameters that differ.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "components/dem/patch/patch_protocol.hpp"
#include "components/dem/patch/patch_unit.hpp"
#include "components/resurfacing/resurfacing_statistics.hpp"
#include "framework/json.hpp"
#include "framework/parameters.hpp"

namespace tidesurf {

/// One row of patches.csv.
struct ResponsePatch {
  std::string orientation;        ///< case name the facet's history came from
  std::size_t facet = 0;
  double initial_slope_deg = 0;
  double slope_variation_deg = 0; ///< the facet's maximum signed slope change
  double a0_mps2 = 0;             ///< |a| at the window start
  long moved = 0;                 ///< grains of the top layer moved significantly
  double resurfaced_pct = 0;
  double first_motion_s = 0;      ///< first record with a grain moved (NaN: none moved)
  double most_moving_s = 0;       ///< record of the largest increase of the moved count (NaN: none)
  double wall_s = 0;
  std::string unit_key;
};

std::string patches_csv(const std::vector<ResponsePatch>& patches);
/// Reads patches.csv; throws RunError naming file, line and column of anything unreadable.
std::vector<ResponsePatch> read_patches_csv(const std::string& path);

/// The DEM parameters of a table, in declaration order: key -> value in SI as text ("%.17g"
/// for numbers, the text for choices and strings). `Parameters` must hold
/// declare_patch_parameters' keys.
std::vector<std::pair<std::string, std::string>> dem_parameters(const Parameters& params);
/// Digest (16 hex digits) of dem_parameters.
std::string dem_digest(const std::vector<std::pair<std::string, std::string>>& dem);
/// Keys whose values differ between a table's parameters and the scenario's (a key present on
/// one side only counts as differing), each as "key (table X, scenario Y)".
std::vector<std::string> differing_parameters(const Json& table_dem, const std::vector<std::pair<std::string, std::string>>& dem);

/// A patch store (study.resurfacing's patch_store) belongs to one set of DEM parameters, named
/// in its store.json. Throws RunError naming the differing parameters when `store` was made for
/// others; writes store.json when the folder has none (`claim`).
void check_patch_store(const std::string& store, const std::vector<std::pair<std::string, std::string>>& dem,
                       bool claim);

/// The bed seed of a table patch: `seed` when bed_seeds is 1 (every patch on one bed, as the
/// seed paper); else seed + (FNV-1a of "<case>/<facet>") mod bed_seeds, a fixed bed per facet
/// whatever the draw, so a rerun or a spot check finds the same unit.
std::uint64_t patch_bed_seed(std::uint64_t seed, long bed_seeds, const std::string& case_name, std::size_t facet);

/// The unit the study runs for `facet` of orientation `case_name` (in
/// response_dir/units/<case>/), from the study's parameters: the spec whose unit_key a
/// finished result must carry to be reused.
PatchUnitSpec study_unit_spec(const Parameters& study, const std::string& response_dir, const std::string& case_name,
                              std::size_t facet, double initial_slope_deg, double slope_variation_deg);

/// The finished result of `spec` for inputs `key`, from the patch store (store/<case>/patch_<facet>/,
/// when `store` is not empty) or else from the run folder (spec.out_dir): how a study skips
/// the patches finished earlier, in any session. False when neither holds it for that key.
bool find_finished_patch(const std::string& store, const std::string& case_name, const PatchUnitSpec& spec,
                         const std::string& key, PatchUnitResult* result);

struct ResponseTable {
  std::string dir;                ///< the folder holding patches.csv, bins.csv, response.json
  std::string digest;
  std::vector<ResponsePatch> patches;
  BinTable bins;
  Json provenance;                ///< response.json
};

/// Load a finished table from its folder or its response.json, binned on the grid its
/// response.json names. Throws RunError when it is not there, incomplete, or its digest is not
/// that of `dem` (the message names the differing parameters).
ResponseTable load_response_table(const std::string& dir_or_json, const std::vector<std::pair<std::string, std::string>>& dem);
/// True if dir/response.json exists (a finished table, whatever its digest).
bool response_table_exists(const std::string& dir);

/// Units in the order that builds each shared tilted bed once: with tilt_reuse, patches whose
/// initial slope rounds to the same step and |a0| to the same 1 % bin share a tilted and settled
/// bed (dem::run_patch's cache key); batch 0 holds the first unit of each such group, batch 1
/// the others, which run after batch 0 and find the bed built. One batch when tilt_reuse is off.
/// `a0` is each unit's patch-frame acceleration at the window start.
std::vector<std::vector<std::size_t>> tilted_bed_batches(const dem::PatchProtocol& protocol, const std::vector<Vec3>& a0);

/// Bin results of the patches (slope, variation, resurfaced %).
BinTable bin_response(const std::vector<ResponsePatch>& patches, const BinEdges& edges);

}  // namespace tidesurf
