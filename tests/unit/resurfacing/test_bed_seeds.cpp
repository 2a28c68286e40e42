// study.resurfacing's bed_seeds: a table spread over several beds (response_table.hpp,
// patch_bed_seed): one bed per facet, fixed whatever the draw, every bed used, and a table of
// several beds is another table (its DEM digest) while bed_seeds 1 keeps the old digests.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>

#include "components/resurfacing/response_table.hpp"
#include "components/resurfacing/resurfacing_study_component.hpp"
#include "framework/errors.hpp"
#include "framework/parameters.hpp"

using namespace tidesurf;

namespace {

Parameters study_with(const std::string& yaml) {
  return validate_parameters(ResurfacingStudy::info().parameters, YAML::Load(yaml), "test.yaml", "components.study",
                             ".", {"type", "ports"});
}

}  // namespace

TEST(BedSeeds, OneBedIsTheSeedsAndSeveralAreSpreadEvenlyAndFixedPerFacet) {
  EXPECT_EQ(patch_bed_seed(7, 1, "x", 123), 7u) << "bed_seeds 1: every patch on the bed of `seed`";
  std::map<std::uint64_t, int> used;
  for (const char* orientation : {"x", "y", "z", "random_0", "random_1"})
    for (std::size_t facet = 0; facet < 400; ++facet) {
      const std::uint64_t s = patch_bed_seed(1, 5, orientation, facet);
      ASSERT_GE(s, 1u);
      ASSERT_LE(s, 5u);
      ASSERT_EQ(s, patch_bed_seed(1, 5, orientation, facet)) << "the same facet, the same bed";
      ++used[s];
    }
  ASSERT_EQ(used.size(), 5u) << "all five beds are used";
  // 2000 facets over 5 beds: 400 each expected, binomial sd 18; 5 sd either side.
  for (const auto& [seed, n] : used) EXPECT_NEAR(n, 400, 90) << "bed " << seed;
  // Another orientation of the same facet index is another patch: not tied to the same bed.
  int same = 0;
  for (std::size_t facet = 0; facet < 400; ++facet) same += patch_bed_seed(1, 5, "x", facet) == patch_bed_seed(1, 5, "y", facet);
  EXPECT_LT(same, 140) << "x and y facets of one index share a bed about 1 time in 5";
}

TEST(BedSeeds, TheUnitRunsOnItsBedAndSeveralBedsAreAnotherTable) {
  const Parameters one = study_with("{seed: 3}");
  const Parameters five = study_with("{seed: 3, bed_seeds: 5}");
  EXPECT_EQ(study_unit_spec(one, "out", "x", 42, 30.0, 0.5).protocol.seed, 3u);
  EXPECT_EQ(study_unit_spec(five, "out", "x", 42, 30.0, 0.5).protocol.seed, patch_bed_seed(3, 5, "x", 42));
  const auto d1 = dem_parameters(one), d5 = dem_parameters(five);
  for (const auto& [k, v] : d1) EXPECT_NE(k, "bed_seeds") << "bed_seeds 1 leaves the digest as before the key";
  EXPECT_EQ(d5.size(), d1.size() + 1);
  EXPECT_EQ(d5.back(), (std::pair<std::string, std::string>{"bed_seeds", "5"}));
  EXPECT_NE(dem_digest(d1), dem_digest(d5));
  EXPECT_THROW(study_with("{bed_seeds: 0}"), InputError);
}

// pile_gravity_scale (12-21) changes nothing on a poured bed: it stays out of a poured table's
// digest (the committed Apophis table keeps its key), and a carved table is keyed by it.
TEST(BedSeeds, ThePileGravityScaleKeysOnlyCarvedTables) {
  const auto has = [](const std::vector<std::pair<std::string, std::string>>& d, const std::string& key) {
    for (const auto& [k, v] : d)
      if (k == key) return true;
    return false;
  };
  const auto poured = dem_parameters(study_with("{pile_gravity_scale: 100}"));
  EXPECT_FALSE(has(poured, "pile_gravity_scale"));
  EXPECT_EQ(dem_digest(poured), dem_digest(dem_parameters(study_with("{}"))));
  const auto carved1 = dem_parameters(study_with("{preparation: carved}"));
  const auto carved100 = dem_parameters(study_with("{preparation: carved, pile_gravity_scale: 100}"));
  EXPECT_TRUE(has(carved1, "pile_gravity_scale"));
  EXPECT_NE(dem_digest(carved1), dem_digest(carved100));
}
