#include "components/resurfacing/response_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "components/dem/patch/patch_parameters.hpp"
#include "components/surface/patch_frame.hpp"
#include "framework/angles.hpp"
#include "framework/digest.hpp"
#include "framework/errors.hpp"

namespace tidesurf {

namespace fs = std::filesystem;

namespace {

// 17 digits: a value read back is the same double, so a live rerun of a patch can be compared
// with the table's bit for bit (10 digits made a moving patch's rerun look different).
std::string num(double v) {
  if (std::isnan(v)) return "nan";
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

const char* kPatchesHeader =
    "orientation,facet,initial_slope_deg,slope_variation_deg,a0_mps2,moved_count,resurfaced_pct,"
    "first_motion_s,most_moving_s,wall_s,unit_key";

// Parameters that steer how a table is computed, not what it holds.
bool operational(const std::string& key) {
  return key == "cache_dir" || key == "threads" || key == "checkpoint_minutes" || key == "snapshot_interval";
}

}  // namespace

std::string patches_csv(const std::vector<ResponsePatch>& patches) {
  std::string s = std::string(kPatchesHeader) + "\n";
  for (const auto& p : patches)
    s += p.orientation + "," + std::to_string(p.facet) + "," + num(p.initial_slope_deg) + "," +
         num(p.slope_variation_deg) + "," + num(p.a0_mps2) + "," + std::to_string(p.moved) + "," +
         num(p.resurfaced_pct) + "," + num(p.first_motion_s) + "," + num(p.most_moving_s) + "," + num(p.wall_s) +
         "," + p.unit_key + "\n";
  return s;
}

std::vector<ResponsePatch> read_patches_csv(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw RunError("cannot read " + path + " (a response table's patches.csv)");
  std::string line;
  if (!std::getline(f, line) || line != kPatchesHeader)
    throw RunError(path + ":1: header is not '" + std::string(kPatchesHeader) + "'");
  std::vector<ResponsePatch> out;
  for (int n = 2; std::getline(f, line); ++n) {
    if (line.empty()) continue;
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    if (c.size() != 11)
      throw RunError(path + ":" + std::to_string(n) + ": " + std::to_string(c.size()) + " columns, expected 11");
    auto number = [&](int k) {
      char* end = nullptr;
      const double v = std::strtod(c[k].c_str(), &end);
      if (c[k].empty() || *end != '\0')
        throw RunError(path + ":" + std::to_string(n) + ": column " + std::to_string(k + 1) + " ('" + c[k] +
                       "') is not a number");
      return v;
    };
    ResponsePatch p;
    p.orientation = c[0];
    p.facet = static_cast<std::size_t>(number(1));
    p.initial_slope_deg = number(2);
    p.slope_variation_deg = number(3);
    p.a0_mps2 = number(4);
    p.moved = static_cast<long>(number(5));
    p.resurfaced_pct = number(6);
    p.first_motion_s = number(7);
    p.most_moving_s = number(8);
    p.wall_s = number(9);
    p.unit_key = c[10];
    out.push_back(p);
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> dem_parameters(const Parameters& params) {
  ParameterSet declared;
  declare_patch_parameters(declared);
  std::vector<std::pair<std::string, std::string>> out;
  char b[40];
  for (const ParamSpec& s : declared.specs()) {
    if (operational(s.key) || inert_patch_key(s.key, params)) continue;
    std::string v;
    switch (s.type) {
      case ParamType::Real: std::snprintf(b, sizeof b, "%.17g", params.real(s.key)), v = b; break;
      case ParamType::Integer: v = std::to_string(params.integer(s.key)); break;
      case ParamType::Boolean: v = params.boolean(s.key) ? "true" : "false"; break;
      case ParamType::String:
      case ParamType::Choice: v = params.string(s.key); break;
      default: continue;  // no other kind is a DEM parameter
    }
    out.emplace_back(s.key, v);
  }
  // A table spread over several beds is another table (1, the default, keeps the digests of
  // the one-bed tables made before the key existed).
  if (params.has("bed_seeds") && params.integer("bed_seeds") > 1)
    out.emplace_back("bed_seeds", std::to_string(params.integer("bed_seeds")));
  return out;
}

std::string dem_digest(const std::vector<std::pair<std::string, std::string>>& dem) {
  Digest d;
  for (const auto& [k, v] : dem) d.add(k + "=" + v + ";");
  return d.hex();
}

std::vector<std::string> differing_parameters(const Json& table_dem,
                                              const std::vector<std::pair<std::string, std::string>>& dem) {
  std::vector<std::string> out;
  std::vector<std::string> seen;
  for (const auto& [k, v] : dem) {
    seen.push_back(k);
    const std::string t = table_dem.is_object() && table_dem.contains(k) && table_dem[k].is_string()
                              ? table_dem[k].get<std::string>()
                              : std::string("(absent)");
    if (t != v) out.push_back(k + " (table " + t + ", scenario " + v + ")");
  }
  if (table_dem.is_object())
    for (auto it = table_dem.begin(); it != table_dem.end(); ++it)
      if (std::find(seen.begin(), seen.end(), it.key()) == seen.end())
        out.push_back(it.key() + " (table " + (it->is_string() ? it->get<std::string>() : it->dump()) +
                      ", scenario (absent))");
  return out;
}

void check_patch_store(const std::string& store, const std::vector<std::pair<std::string, std::string>>& dem,
                       bool claim) {
  const std::string json = store + "/store.json";
  const std::string want = dem_digest(dem);
  if (fs::exists(json)) {
    const Json j = read_json_file(json);
    const std::string have = j.value("dem_digest", std::string());
    if (have == want) return;
    std::string list;
    for (const auto& d : differing_parameters(j.value("dem_parameters_si", Json::object()), dem))
      list += (list.empty() ? "" : "; ") + d;
    throw RunError("patch store " + store + " keeps patches of DEM digest " + have + ", this scenario's DEM "
                   "parameters give " + want + " (" + (list.empty() ? std::string("none differ by name") : list) +
                   "): name another patch_store folder for these parameters");
  }
  if (!claim) return;
  Json j = Json::object();
  j["what"] = "finished DEM patches of one response table, <orientation>/patch_<facet>/{result.json,moved.csv}";
  j["dem_digest"] = want;
  Json& si = j["dem_parameters_si"] = Json::object();
  for (const auto& [k, v] : dem) si[k] = v;
  fs::create_directories(store);
  write_file_atomic(json, json_text(j));
}

std::uint64_t patch_bed_seed(std::uint64_t seed, long bed_seeds, const std::string& case_name, std::size_t facet) {
  if (bed_seeds <= 1) return seed;
  Digest d;
  d.add(case_name + "/" + std::to_string(facet));
  return seed + d.value() % static_cast<std::uint64_t>(bed_seeds);
}

PatchUnitSpec study_unit_spec(const Parameters& study, const std::string& response_dir, const std::string& case_name,
                              std::size_t facet, double initial_slope_deg, double slope_variation_deg) {
  PatchUnitSpec spec;
  spec.protocol = patch_protocol_from(study, response_dir);
  if (study.has("bed_seeds"))
    spec.protocol.seed = patch_bed_seed(spec.protocol.seed, study.integer("bed_seeds"), case_name, facet);
  spec.protocol.threads = 1;  // units are the parallel grain of a study; results do not depend on it
  spec.facet = facet;
  spec.out_dir = response_dir + "/units/" + case_name;
  spec.snapshot_interval = study.real("snapshot_interval");
  spec.top_layer_factor = study.real("top_layer");
  spec.initial_slope_deg = initial_slope_deg;
  spec.max_slope_change_deg = slope_variation_deg;
  return spec;
}

bool find_finished_patch(const std::string& store, const std::string& case_name, const PatchUnitSpec& spec,
                         const std::string& key, PatchUnitResult* result) {
  return (!store.empty() && read_patch_result(store + "/" + case_name, spec.facet, key, result)) ||
         read_patch_result(spec.out_dir, spec.facet, key, result);
}

bool response_table_exists(const std::string& dir) { return fs::exists(dir + "/response.json"); }

ResponseTable load_response_table(const std::string& where, const std::vector<std::pair<std::string, std::string>>& dem) {
  const bool is_json = fs::path(where).extension() == ".json";
  ResponseTable t;
  t.dir = is_json ? fs::path(where).parent_path().string() : where;
  if (t.dir.empty()) t.dir = ".";
  const std::string json = t.dir + "/response.json";
  if (!fs::exists(json))
    throw RunError("response table " + where + ": no response.json there (a table folder holds patches.csv, "
                   "bins.csv and response.json)");
  t.provenance = read_json_file(json);
  t.digest = t.provenance.value("dem_digest", std::string());
  const std::string want = dem_digest(dem);
  if (t.digest != want) {
    std::string list;
    for (const auto& d : differing_parameters(t.provenance.value("dem_parameters_si", Json::object()), dem))
      list += (list.empty() ? "" : "; ") + d;
    throw RunError("response table " + json + " has DEM digest " + t.digest + " but this scenario's DEM parameters "
                   "give " + want + ": it was computed for other DEM parameters (" +
                   (list.empty() ? std::string("none differ by name: another digest rule") : list) +
                   "). Use the scenario's parameters, name another table, or compute a new one in another folder");
  }
  t.patches = read_patches_csv(t.dir + "/patches.csv");
  // The table's own grid (response.json), so that a later default cannot rebin it silently.
  BinEdges edges = BinEdges::study();
  const Json& p = t.provenance.value("protocol", Json::object());
  if (p.contains("slope_edges_deg") && p.contains("variation_edges_deg")) {
    edges.slope_deg = p["slope_edges_deg"].get<std::vector<double>>();
    edges.dslope_deg = p["variation_edges_deg"].get<std::vector<double>>();
  }
  t.bins = bin_response(t.patches, edges);
  return t;
}

std::vector<std::vector<std::size_t>> tilted_bed_batches(const dem::PatchProtocol& P, const std::vector<Vec3>& a0) {
  std::vector<std::vector<std::size_t>> batches(1);
  if (!(P.tilt_reuse_deg > 0)) {
    for (std::size_t u = 0; u < a0.size(); ++u) batches[0].push_back(u);
    return batches;
  }
  // The rounding of run_patch's tilted-bed key (patch_protocol.cpp): slope to the reuse step,
  // |a0| to 1 % bins of its logarithm.
  std::set<std::pair<long, long>> seen;
  batches.resize(2);
  for (std::size_t u = 0; u < a0.size(); ++u) {
    const double slope = rad_to_deg(patch_slope(a0[u]));
    const std::pair<long, long> group{std::lround(slope / P.tilt_reuse_deg), std::lround(std::log(a0[u].norm()) / 0.01)};
    batches[seen.insert(group).second ? 0 : 1].push_back(u);
  }
  return batches;
}

BinTable bin_response(const std::vector<ResponsePatch>& patches, const BinEdges& edges) {
  std::vector<PatchResult> r;
  r.reserve(patches.size());
  // Patches beyond the grid are clamped into its edge bins, as facets are (one rule for both).
  for (const auto& p : patches)
    r.push_back({std::clamp(p.initial_slope_deg, edges.slope_deg.front(), edges.slope_deg.back()),
                 std::clamp(p.slope_variation_deg, edges.dslope_deg.front(), edges.dslope_deg.back()),
                 p.resurfaced_pct});
  BinTable t = bin_patch_results(r, edges);
  for (const auto& p : patches)
    t.clamped += bin_index(edges.slope_deg, p.initial_slope_deg) < 0 ||
                 bin_index(edges.dslope_deg, p.slope_variation_deg) < 0;
  return t;
}

}  // namespace tidesurf
