#include "components/dem/patch/patch_parameters.hpp"

#include "components/dem/engine/neighbor_list.hpp"
#include "components/dem/patch/patch_unit.hpp"
#include "framework/angles.hpp"

#include <algorithm>
#include <iterator>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace tidesurf {

namespace {
// The defaults are the engine's own (DemParams, BedSpec, PatchProtocol, QuiescentSkip,
// PatchUnitSpec): written here in the declared unit, so the two cannot drift apart
// (PatchParameters.DeclaredDefaultsAreTheStructDefaults checks every key).
std::string text(double value_in_unit, const std::string& unit = "") {
  char b[64];
  std::snprintf(b, sizeof b, "%.15g", value_in_unit);
  std::string t = b;
  const auto e = t.find("e-0");
  if (e != std::string::npos) t.erase(e + 2, 1);  // 1e-05 -> 1e-5
  return unit.empty() ? t : t + " " + unit;
}
}  // namespace

void declare_patch_parameters(ParameterSet& p) {
  const dem::DemParams d;
  const dem::BedSpec b;
  const dem::PatchProtocol P;
  const dem::QuiescentSkip q;
  const PatchUnitSpec u;
  p.integer("particles", text(static_cast<double>(b.count)), "Spheres in the bed (the seed's 7141 fill 8 x 8 m about 0.6 m deep; ~35000 for 3 m).")
      .range(2, 1e7);
  p.real("box", "m", text(d.Lx, "m"), "Side of the square periodic patch (Lx = Ly).").above(0);
  p.choice("preparation", {"poured", "carved"}, dem::to_string(b.preparation),
           "How the bed is made: poured (a random column settled under stepped-down gravity) or carved (the seed's: "
           "a rubble pile collapsed under its own gravity, a column carved from its centre and laid on the plane; "
           "docs/dem.md \"Carved beds\").");
  p.integer("pile_grains", text(static_cast<double>(b.pile.count)), "carved: grains in the rubble pile (the seed's 'just over 11,000').")
      .range(100, 1e7);
  p.real("pile_gravity_scale", "1", "1",
         "carved: the pile collapses under this many times Newton's G, sqrt(scale) times sooner. A shortcut with a "
         "bias: on 4 m beds (5 seeds, docs/dem.md \"Carved beds\") 10 fails 1.0 +- 1.2 deg and 100 1.3 +- 2.1 deg "
         "below 1.")
      .range(1, 1e4);
  p.real("r_min", "cm", text(b.r_min * 100, "cm"), "Smallest grain radius.").above(0);
  p.real("r_max", "cm", text(b.r_max * 100, "cm"), "Largest grain radius.").above(0);
  p.real("size_slope", "1", text(b.size_slope), "Cumulative power-law slope of the size distribution, N(>R) ~ R^-slope.").above(0);
  p.real("bulk_density", "g/cm^3", text(b.bulk_density / 1000, "g/cm^3"), "Target bulk density of the bed (sets the grain density).").above(0);
  p.integer("seed", text(static_cast<double>(P.seed)), "Bed seed (beds are cached by their parameters and seed).").at_least(0);
  p.real("eps_n", "1", text(d.eps_n), "Normal coefficient of restitution.").range(1e-6, 1);
  p.real("eps_t", "1", text(d.eps_t), "Tangential coefficient of restitution (sets the tangential dashpot).").range(1e-6, 1);
  p.real("mu_s", "1", text(d.mu_s), "Static friction coefficient.").at_least(0);
  p.real("mu_r", "1", text(d.mu_r), "Rolling friction coefficient.").at_least(0);
  p.real("mu_t", "1", text(d.mu_t), "Twisting friction coefficient.").at_least(0);
  p.real("beta", "1", text(d.beta), "Shape parameter (contact radius / R_r) of rolling and twisting.").above(0);
  p.choice("contact_law", {"constant_stiffness", "seed_table"}, dem::to_string(P.params.contact_law),
           "seed_table (the default patch's): k_n proportional to the reduced mass and C_t = C_n, which reproduces "
           "the seed's Table 1 (C_n = C_t in [9.78, 263] kg/s): one natural frequency for every pair, dt ~7 ms "
           "(docs/dem.md \"The seed's contact\"). constant_stiffness: one k_n for every pair (expected_speed's "
           "overlap rule, or k_n), stiffer and 5-16x more steps; expected_speed and max_overlap apply to it only.");
  p.real("seed_damping_min", "kg/s", text(d.seed_damping_min, "kg/s"),
         "seed_table: C_n = C_t of two smallest grains (the table's lower end); sets the common natural frequency.")
      .above(0);
  p.real("expected_speed", "m/s", text(d.expected_speed, "m/s"), "Largest expected impact speed, for the overlap rule of k_n.").above(0);
  p.real("max_overlap", "1", text(d.max_overlap_fraction), "Overlap allowed at the expected speed, fraction of the smallest radius.")
      .range(1e-5, 0.2);
  p.real("k_n", "N/m", text(d.k_n, "N/m"), "Normal stiffness (0: from the overlap rule; seed_table: of two smallest grains, 0: from seed_damping_min).").at_least(0);
  p.real("steps_per_collision", "1", text(d.steps_per_collision), "N in dt = (pi/N) sqrt(mu_min/k_n).").at_least(5);
  p.real("dt", "s", text(d.dt, "s"), "Timestep (0: from the rule above).").at_least(0);
  p.real("tilt_time", "h", text(P.tilt_time / 3600, "h"), "Time over which the acceleration turns from the bed normal to the facet's.").at_least(0);
  p.real("settle_time", "h", text(P.settle_time / 3600, "h"), "Settling under the facet's initial acceleration before the encounter.").at_least(0);
  p.real("threshold", "1", text(P.threshold), "A grain moved significantly when its displacement exceeds threshold x R.").above(0);
  p.real("top_layer", "1", text(u.top_layer_factor), "Depth of the observed top layer, in units of R_max.").above(0);
  p.real("record_interval", "s", text(P.record_interval, "s"), "Rows of moved.csv during the encounter.").above(0);
  p.real("snapshot_interval", "s", text(u.snapshot_interval, "s"), "Particle snapshots in particles.pvd (0: none; < 0: start and end only).");
  p.real("checkpoint_minutes", "min", text(P.checkpoint_minutes, "min"), "Wall time between checkpoints of the bed build, tilt, settle and encounter (0: stage ends only); a rerun resumes from the last.").at_least(0);
  p.real("tilt_reuse", "deg", text(P.tilt_reuse_deg, "deg"),
         "Shortcut: patches whose initial slope rounds to the same value at this step (and |g| within 1 %) reuse "
         "one tilted bed (0: only identical ones).")
      .at_least(0);
  p.real("quiescent_skip", "1", text(q.wake_change),
         "Shortcut: while the bed is at rest, skip simulated time until the drive has changed by this fraction of "
         "|g| (0: off). 1e-4 with rest_acceleration 2e-5 matched full runs near failure at expected_speed 0.002 and "
         "0.006 m/s but not at 0.02 m/s (38 deg: 11 moved against 2); 1e-3 (0.06 deg of tilt) set off a false "
         "landslide (docs/dem.md).")
      .range(0, 0.1);
  p.boolean("quiescent_all_stages", P.quiescent_all_stages ? "true" : "false", "Quiescent skip also in the tilt and settle (faster, but a bed tilted "
            "in jumps ends in a different state; by default they run in full and are shared via tilt_reuse).");
  p.real("rest_speed", "m/s", text(q.rest_speed, "m/s"), "Quiescent skip: at rest needs every grain slower than this "
         "(translation and R|w|).").above(0);
  p.real("rest_acceleration", "1", text(q.rest_acceleration), "Quiescent skip: at rest also needs the median net acceleration "
         "|F/m + g| below this fraction of |g| (at most half of quiescent_skip).").above(0);
  p.real("skip_displacement", "m", text(q.skip_displacement, "m"), "Quiescent skip: a jump is at most this over the fastest grain's "
         "speed long (bounds the travel a jump can miss).").above(0);
  p.real("freeze_depth", "m", text(P.freeze_depth, "m"), "Shortcut: freeze the grains whose centre lies deeper than this below the bed "
         "surface when the tilt starts (0: off).").at_least(0);
  const dem::ActiveSet& a = P.active_set;
  p.real("sleep_speed", "m/s", text(a.sleep_speed, "m/s"),
         "Shortcut, on by default (0: off, the full computation). The active set: a grain slower than this "
         "(translation and R|w|) whose net acceleration |F/m + g| is below sleep_acceleration |g| at sleep_checks "
         "consecutive checks sleeps: held fixed, its contacts kept; it wakes when the drive or an awake neighbour "
         "disturbs it (docs/dem.md \"Active set\"). Validated near failure (contact law 2, 4 x 4 m beds, 34.5 deg "
         "+ 3 deg, 5 bed seeds): resurfaced % -0.57 +- 1.46 % from the full runs, inside their bed-to-bed sd of 3.46 %; "
         "64-67 % of the grain-steps slept (docs/accuracy-vs-speed.md \"Near failure\").")
      .at_least(0);
  p.real("sleep_acceleration", "1", text(a.sleep_acceleration),
         "Active set: a grain at rest needs |F/m + g| below this fraction of |g|.")
      .above(0);
  p.real("wake_acceleration", "1", text(a.wake_acceleration),
         "Active set: a sleeper wakes when |F/m + g(t)| exceeds this fraction of |g| (above sleep_acceleration).")
      .above(0);
  p.integer("sleep_checks", text(static_cast<double>(a.sleep_checks)),
            "Active set: consecutive checks at rest before a grain sleeps.")
      .range(1, 1e6);
  p.integer("sleep_check_interval", text(static_cast<double>(a.check_interval)),
            "Active set: steps between the rest checks (the touch wake is tested every step).")
      .range(1, 1e6);
  p.choice("self_gravity", {"none", "slab", "direct"}, dem::to_string(P.self_gravity.mode),
           "Patch self-gravity beyond the tape's (which holds the layer's mean pull at the surface): slab = "
           "4 pi G sigma_above upward, direct = pairwise sum + far field (O(N^2), at each neighbour rebuild).");
  p.path("cache_dir", "", "Folder of cached beds and tilted beds (default: DIR/bed_cache).").optional_value();
  p.integer("threads", text(P.threads), "Threads of one patch (0: automatic, one or all, whichever is measured faster as the run goes: two threads run ~30x slower than one while another job holds a core; results do not depend on it).").at_least(0);
}

bool inert_patch_key(const std::string& key, const Parameters& p) {
  static const char* const active_set_keys[] = {"sleep_speed", "sleep_acceleration", "wake_acceleration",
                                                "sleep_checks", "sleep_check_interval"};
  const bool active_set_key = std::find(std::begin(active_set_keys), std::end(active_set_keys), key) !=
                              std::end(active_set_keys);
  if (key == "pile_gravity_scale") return p.string("preparation") != "carved";
  return active_set_key && p.real("sleep_speed") == 0.0;
}

dem::PatchProtocol patch_protocol_from(const Parameters& p, const std::string& out_dir) {
  dem::PatchProtocol P;
  P.params.Lx = P.params.Ly = p.real("box");
  P.params.eps_n = p.real("eps_n");
  P.params.eps_t = p.real("eps_t");
  P.params.mu_s = p.real("mu_s");
  P.params.mu_r = p.real("mu_r");
  P.params.mu_t = p.real("mu_t");
  P.params.beta = p.real("beta");
  P.params.contact_law = dem::parse_contact_law(p.string("contact_law"));
  P.params.seed_damping_min = p.real("seed_damping_min");
  P.params.expected_speed = p.real("expected_speed");
  P.params.max_overlap_fraction = p.real("max_overlap");
  P.params.k_n = p.real("k_n");
  P.params.steps_per_collision = p.real("steps_per_collision");
  P.params.dt = p.real("dt");
  P.bed.count = static_cast<std::size_t>(p.integer("particles"));
  P.bed.r_min = p.real("r_min");
  P.bed.r_max = p.real("r_max");
  if (!(P.bed.r_max > P.bed.r_min)) p.fail("r_max", "r_max must exceed r_min");
  const double min_box = dem::narrowest_periodic_box(P.bed.r_max, P.params.skin);
  if (P.params.Lx < min_box)
    p.fail("box", "the box must be at least " + std::to_string(min_box) + " m wide for r_max = " +
                      std::to_string(P.bed.r_max) + " m (3 neighbour cells of 2 r_max + skin)");
  P.bed.size_slope = p.real("size_slope");
  P.bed.preparation = dem::parse_bed_preparation(p.string("preparation"));
  P.bed.pile.count = static_cast<std::size_t>(p.integer("pile_grains"));
  P.bed.pile.G = dem::RubblePileSpec{}.G * p.real("pile_gravity_scale");
  P.bed.bulk_density = p.real("bulk_density");
  P.seed = static_cast<std::uint64_t>(p.integer("seed"));
  P.tilt_time = p.real("tilt_time");
  P.settle_time = p.real("settle_time");
  P.threshold = p.real("threshold");
  P.record_interval = p.real("record_interval");
  P.checkpoint_minutes = p.real("checkpoint_minutes") / 60.0;
  P.tilt_reuse_deg = rad_to_deg(p.real("tilt_reuse"));
  P.cache_dir = p.has("cache_dir") ? p.string("cache_dir") : out_dir + "/bed_cache";
  P.threads = static_cast<int>(p.integer("threads"));
  P.quiescent.wake_change = p.real("quiescent_skip");
  P.quiescent.rest_speed = p.real("rest_speed");
  P.quiescent.rest_acceleration = p.real("rest_acceleration");
  P.quiescent.skip_displacement = p.real("skip_displacement");
  P.quiescent_all_stages = p.boolean("quiescent_all_stages");
  if (P.quiescent.wake_change > 0 && P.quiescent.rest_acceleration > 0.5 * P.quiescent.wake_change)
    p.fail("rest_acceleration", "rest_acceleration must be at most half of quiescent_skip (" +
                                    std::to_string(P.quiescent.wake_change) + ") when the skip is on");
  P.freeze_depth = p.real("freeze_depth");
  P.active_set.sleep_speed = p.real("sleep_speed");
  P.active_set.sleep_acceleration = p.real("sleep_acceleration");
  P.active_set.wake_acceleration = p.real("wake_acceleration");
  P.active_set.sleep_checks = p.integer("sleep_checks");
  P.active_set.check_interval = p.integer("sleep_check_interval");
  try {
    dem::validate(P.active_set);
  } catch (const dem::DemParamError& e) {
    p.fail(e.field == "check_interval" ? "sleep_check_interval" : e.field, e.what());
  }
  P.self_gravity.mode = dem::parse_self_gravity_mode(p.string("self_gravity"));
  try {
    dem::validate(P.params);
  } catch (const dem::DemParamError& e) {
    // The scenario key of the DemParams field (the others are not scenario parameters).
    static const std::pair<const char*, const char*> keys[] = {
        {"Lx", "box"}, {"Ly", "box"}, {"max_overlap_fraction", "max_overlap"}};
    std::string key = e.field;
    for (const auto& [field, k] : keys)
      if (e.field == field) key = k;
    if (!p.has(key)) key = "box";
    p.fail(key, std::string("invalid DEM parameters: ") + e.what());
  }
  return P;
}

}  // namespace tidesurf
