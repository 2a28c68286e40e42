// The patch's declared parameters turned into the DEM protocol: a value the declaration lets
// through but the engine refuses is reported at its own key, file and line.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "components/dem/patch_parameters.hpp"
#include "framework/errors.hpp"

using namespace tidesurf;

namespace {
dem::PatchProtocol protocol_of(const std::string& yaml) {
  ParameterSet set;
  declare_patch_parameters(set);
  const Parameters p = validate_parameters(set, YAML::Load(yaml), "scenario.yaml", "components.patch", ".", {});
  return patch_protocol_from(p, "out");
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
}
