// The patch's declared parameters turned into the DEM protocol: a value the declaration lets
// through but the engine refuses is reported at its own key, file and line.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <string>

#include "components/dem/patch/bed_builder.hpp"
#include "components/dem/patch/patch_parameters.hpp"
#include "components/dem/patch/patch_unit.hpp"
#include "framework/errors.hpp"

using namespace tidesurf;

namespace {
Parameters parameters_of(const std::string& yaml) {
  ParameterSet set;
  declare_patch_parameters(set);
  return validate_parameters(set, YAML::Load(yaml), "scenario.yaml", "components.patch", ".", {});
}
dem::PatchProtocol protocol_of(const std::string& yaml) { return patch_protocol_from(parameters_of(yaml), "out"); }

// The InputError a scenario gets for `yaml`; "" when it is accepted.
std::string refusal(const std::string& yaml) {
  std::string what;
  try { protocol_of(yaml); } catch (const InputError& e) { what = e.what(); }
  return what;
}
}  // namespace

TEST(PatchParameters, EngineRefusalNamesTheKeyThatFailed) {
  // max_overlap is declared up to 0.2; the engine takes less than 0.1.
  try {
    protocol_of("box: 4 m\nmax_overlap: 0.15\n");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("max_overlap"), std::string::npos) << what;
    EXPECT_EQ(what.find("eps_n"), std::string::npos) << what;
    EXPECT_EQ(e.where().line, 2) << what;
  }
}

TEST(PatchParameters, SeedTableAndCarvedBedAreParsed) {
  const dem::PatchProtocol P =
      protocol_of("contact_law: seed_table\nseed_damping_min: 20 kg/s\npreparation: carved\npile_grains: 5000\n");
  EXPECT_EQ(P.params.contact_law, dem::ContactLaw::seed_table);
  EXPECT_DOUBLE_EQ(P.params.seed_damping_min, 20.0);
  EXPECT_EQ(P.bed.preparation, dem::BedPreparation::carved);
  EXPECT_EQ(P.bed.pile.count, 5000u);
  EXPECT_DOUBLE_EQ(P.bed.pile.G, dem::RubblePileSpec{}.G);  // Newton's unless scaled
  const dem::PatchProtocol fast = protocol_of("preparation: carved\npile_gravity_scale: 100\n");
  EXPECT_NEAR(fast.bed.pile.G, 100 * 6.67430e-11, 1e-20);
  EXPECT_NE(refusal("pile_gravity_scale: 0.5\n").find("pile_gravity_scale"), std::string::npos);
}

TEST(PatchParameters, TheActiveSetIsParsedAndItsHysteresisChecked) {
  // On by default with the thresholds validated near failure; sleep_speed: 0 turns it off.
  const dem::PatchProtocol byDefault = protocol_of("{}");
  EXPECT_TRUE(byDefault.active_set.enabled());
  EXPECT_DOUBLE_EQ(byDefault.active_set.sleep_speed, dem::validated_active_set().sleep_speed);
  EXPECT_DOUBLE_EQ(byDefault.active_set.wake_acceleration, dem::validated_active_set().wake_acceleration);
  EXPECT_FALSE(protocol_of("sleep_speed: 0 m/s\n").active_set.enabled());
  const dem::PatchProtocol P = protocol_of("sleep_speed: 1e-7 m/s\nsleep_acceleration: 5e-4\nwake_acceleration: 2e-3\n"
                                           "sleep_checks: 5\nsleep_check_interval: 10\n");
  EXPECT_TRUE(P.active_set.enabled());
  EXPECT_DOUBLE_EQ(P.active_set.sleep_speed, 1e-7);
  EXPECT_DOUBLE_EQ(P.active_set.sleep_acceleration, 5e-4);
  EXPECT_DOUBLE_EQ(P.active_set.wake_acceleration, 2e-3);
  EXPECT_EQ(P.active_set.sleep_checks, 5);
  EXPECT_EQ(P.active_set.check_interval, 10);
  const std::string what = refusal("sleep_speed: 1e-7 m/s\nsleep_acceleration: 5e-3\nwake_acceleration: 2e-3\n");
  EXPECT_NE(what.find("scenario.yaml:3"), std::string::npos) << what;
  EXPECT_NE(what.find("wake_acceleration"), std::string::npos) << what;
  EXPECT_NE(what.find("must exceed sleep_acceleration"), std::string::npos) << what;
  // Off, the thresholds are not checked against each other (nothing reads them).
  EXPECT_EQ(refusal("sleep_speed: 0 m/s\nsleep_acceleration: 5e-3\nwake_acceleration: 2e-3\n"), "");
}

TEST(PatchParameters, DeclaredDefaultsAreTheStructDefaults) {
  // Every declared key, read at its default, against the engine's struct default (the one place
  // the defaults are written). A key added to the declaration without a row here fails.
  ParameterSet set;
  declare_patch_parameters(set);
  const Parameters p = parameters_of("{}");
  const dem::PatchProtocol P = patch_protocol_from(p, "out");
  const dem::DemParams d;
  const dem::BedSpec b;
  const dem::PatchProtocol D;
  const PatchUnitSpec u;
  using Num = std::pair<double, double>;  // (from the declaration, from the struct)
  const std::map<std::string, Num> rows = {
      // the engine (DemParams)
      {"box", {P.params.Lx, d.Lx}}, {"eps_n", {P.params.eps_n, d.eps_n}}, {"eps_t", {P.params.eps_t, d.eps_t}},
      {"mu_s", {P.params.mu_s, d.mu_s}}, {"mu_r", {P.params.mu_r, d.mu_r}}, {"mu_t", {P.params.mu_t, d.mu_t}},
      {"beta", {P.params.beta, d.beta}}, {"seed_damping_min", {P.params.seed_damping_min, d.seed_damping_min}},
      {"expected_speed", {P.params.expected_speed, d.expected_speed}}, {"k_n", {P.params.k_n, d.k_n}},
      {"max_overlap", {P.params.max_overlap_fraction, d.max_overlap_fraction}}, {"dt", {P.params.dt, d.dt}},
      {"steps_per_collision", {P.params.steps_per_collision, d.steps_per_collision}},
      // the bed (BedSpec) and its seed
      {"particles", {double(P.bed.count), double(b.count)}}, {"r_min", {P.bed.r_min, b.r_min}},
      {"pile_grains", {double(P.bed.pile.count), double(b.pile.count)}},
      {"pile_gravity_scale", {P.bed.pile.G, b.pile.G}}, {"r_max", {P.bed.r_max, b.r_max}},
      {"size_slope", {P.bed.size_slope, b.size_slope}}, {"bulk_density", {P.bed.bulk_density, b.bulk_density}},
      {"seed", {double(P.seed), double(D.seed)}},
      // the protocol (PatchProtocol) and its shortcuts (QuiescentSkip)
      {"tilt_time", {P.tilt_time, D.tilt_time}}, {"settle_time", {P.settle_time, D.settle_time}},
      {"threshold", {P.threshold, D.threshold}}, {"record_interval", {P.record_interval, D.record_interval}},
      {"checkpoint_minutes", {P.checkpoint_minutes, D.checkpoint_minutes}}, {"threads", {P.threads, D.threads}},
      {"tilt_reuse", {P.tilt_reuse_deg, D.tilt_reuse_deg}}, {"freeze_depth", {P.freeze_depth, D.freeze_depth}},
      {"quiescent_skip", {P.quiescent.wake_change, D.quiescent.wake_change}},
      {"quiescent_all_stages", {P.quiescent_all_stages, D.quiescent_all_stages}},
      {"rest_speed", {P.quiescent.rest_speed, D.quiescent.rest_speed}},
      {"rest_acceleration", {P.quiescent.rest_acceleration, D.quiescent.rest_acceleration}},
      {"skip_displacement", {P.quiescent.skip_displacement, D.quiescent.skip_displacement}},
      // the active set (on by default: validated_active_set)
      {"sleep_speed", {P.active_set.sleep_speed, D.active_set.sleep_speed}},
      {"sleep_acceleration", {P.active_set.sleep_acceleration, D.active_set.sleep_acceleration}},
      {"wake_acceleration", {P.active_set.wake_acceleration, D.active_set.wake_acceleration}},
      {"sleep_checks", {static_cast<double>(P.active_set.sleep_checks), static_cast<double>(D.active_set.sleep_checks)}},
      {"sleep_check_interval",
       {static_cast<double>(P.active_set.check_interval), static_cast<double>(D.active_set.check_interval)}},
      // the unit (PatchUnitSpec)
      {"top_layer", {p.real("top_layer"), u.top_layer_factor}},
      {"snapshot_interval", {p.real("snapshot_interval"), u.snapshot_interval}},
  };
  for (const ParamSpec& spec : set.specs()) {
    if (spec.key == "preparation") {
      EXPECT_EQ(P.bed.preparation, b.preparation);
    } else if (spec.key == "contact_law") {
      EXPECT_EQ(P.params.contact_law, D.params.contact_law);
      EXPECT_EQ(P.params.contact_law, dem::ContactLaw::seed_table) << "the default patch has the seed's contact";
    } else if (spec.key == "self_gravity") {
      EXPECT_EQ(P.self_gravity.mode, D.self_gravity.mode);
    } else if (spec.key == "cache_dir") {
      EXPECT_EQ(P.cache_dir, "out/bed_cache");  // no struct default: the run folder's
    } else {
      const auto row = rows.find(spec.key);
      ASSERT_NE(row, rows.end()) << "declared key '" << spec.key << "' has no struct default in this test";
      const auto [declared, engine] = row->second;
      // Written in the declared unit with 15 digits and converted back: equal to rounding.
      EXPECT_DOUBLE_EQ(declared, engine) << spec.key << " (declared " << spec.default_text << ")";
    }
  }
}

TEST(PatchParameters, EveryEngineFieldRefusalNamesThatField) {
  // dem::validate: each DemParams field set out of range is reported as itself.
  const std::vector<std::pair<std::string, std::function<void(dem::DemParams&)>>> bad = {
      {"Lx", [](dem::DemParams& d) { d.Lx = 0; }},
      {"Ly", [](dem::DemParams& d) { d.Ly = -1; }},
      {"ceiling", [](dem::DemParams& d) { d.ceiling = 0; }},
      {"eps_n", [](dem::DemParams& d) { d.eps_n = 1.5; }},
      {"eps_t", [](dem::DemParams& d) { d.eps_t = 0; }},
      {"mu_s", [](dem::DemParams& d) { d.mu_s = -0.1; }},
      {"mu_r", [](dem::DemParams& d) { d.mu_r = -0.1; }},
      {"mu_t", [](dem::DemParams& d) { d.mu_t = -0.1; }},
      {"beta", [](dem::DemParams& d) { d.beta = 0; }},
      {"expected_speed", [](dem::DemParams& d) { d.expected_speed = 0; }},
      {"max_overlap_fraction", [](dem::DemParams& d) { d.max_overlap_fraction = 0.1; }},
      {"k_n", [](dem::DemParams& d) { d.k_n = -1; }},
      {"seed_damping_min", [](dem::DemParams& d) { d.seed_damping_min = 0; }},
      {"steps_per_collision", [](dem::DemParams& d) { d.steps_per_collision = 0; }},
      {"dt", [](dem::DemParams& d) { d.dt = -1e-3; }},
      {"skin", [](dem::DemParams& d) { d.skin = 0; }},
      {"overlap_stop_fraction", [](dem::DemParams& d) { d.overlap_stop_fraction = 0; }},
      {"energy_growth_tolerance", [](dem::DemParams& d) { d.energy_growth_tolerance = 0; }},
      {"energy_check_interval", [](dem::DemParams& d) { d.energy_check_interval = 0; }},
  };
  for (const auto& [field, spoil] : bad) {
    dem::DemParams d;
    spoil(d);
    try {
      dem::validate(d);
      ADD_FAILURE() << field << ": accepted";
    } catch (const dem::DemParamError& e) {
      EXPECT_EQ(e.field, field);
      EXPECT_EQ(std::string(e.what()).rfind("DemParams." + field + " = ", 0), 0u) << e.what();
    }
  }
  // The bed: each BedSpec field likewise (sample_radii is where a bed starts).
  const std::vector<std::pair<std::string, std::function<void(dem::BedSpec&)>>> bad_bed = {
      {"count", [](dem::BedSpec& b) { b.count = 0; }},
      {"r_min", [](dem::BedSpec& b) { b.r_min = 0; }},
      {"r_max", [](dem::BedSpec& b) { b.r_max = 0.5 * b.r_min; }},
      {"size_slope", [](dem::BedSpec& b) { b.size_slope = 0; }},
  };
  for (const auto& [field, spoil] : bad_bed) {
    dem::BedSpec b;
    spoil(b);
    try {
      dem::sample_radii(b, 1);
      ADD_FAILURE() << field << ": accepted";
    } catch (const dem::DemParamError& e) {
      EXPECT_EQ(e.field, field);
      EXPECT_EQ(std::string(e.what()).rfind("BedSpec." + field + " = ", 0), 0u) << e.what();
    }
  }
}

TEST(PatchParameters, ScenarioRefusalNamesTheKeyOfEachClass) {
  // One bad value per class of parameter (box, bed, contact, stiffness, protocol, shortcuts):
  // the message names that key, never another one (the engine's first field, eps_n, included).
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"box", "box: 0.5 m\n"},                                   // box: too small for r_max
      {"r_max", "r_min: 10 cm\nr_max: 8 cm\n"},                  // bed
      {"particles", "particles: 1\n"},                           // bed
      {"eps_t", "eps_t: 1.2\n"},                                 // contact: restitution
      {"mu_r", "mu_r: -1\n"},                                    // contact: friction
      {"beta", "beta: 0\n"},                                     // contact: shape
      {"max_overlap", "max_overlap: 0.15\n"},                    // stiffness, engine refusal
      {"steps_per_collision", "steps_per_collision: 2\n"},       // stiffness
      {"seed_damping_min", "seed_damping_min: 0 kg/s\n"},        // stiffness (seed table)
      {"tilt_time", "tilt_time: -1 h\n"},                        // protocol
      {"threshold", "threshold: 0\n"},                           // observer
      {"rest_acceleration", "quiescent_skip: 1e-4\nrest_acceleration: 1e-4\n"},  // shortcut
  };
  for (const auto& [key, yaml] : cases) {
    const std::string what = refusal(yaml);
    ASSERT_FALSE(what.empty()) << key << ": accepted";
    EXPECT_NE(what.find(key), std::string::npos) << key << ": " << what;
    if (key != "eps_t") EXPECT_EQ(what.find("eps_n"), std::string::npos) << key << ": " << what;
  }
}
