// moved.csv's two counts on a tiny bed whose movers are known: "moved" (|d| since the
// encounter start > threshold R) and "moving" (displaced by more than threshold R since the
// previous record); reading old and new moved.csv files back; the peak for result.json.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "components/dem/patch/patch_protocol.hpp"
#include "dem_test_util.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

namespace {

// Three grains of R = 0.1 m far apart in free space (no floor, no drive): the threshold
// 0.5 R is 5 cm. Grain 0 coasts at 0.1 m/s (10 cm per 1 s record: moving), grain 1 creeps at
// 0.03 m/s (3 cm per record: never moving, but past 5 cm in all after two records), grain 2
// rests.
DemSystem three_grains() {
  DemParams p = tidesurf::dem::testing::free_space_params();
  DemSystem s(p, {0.1, 0.1, 0.1}, {Vec3(0.5, 0.5, 1.0), Vec3(0.5, 2.0, 1.0), Vec3(2.5, 3.0, 1.0)}, 3000.0);
  s.set_acceleration([](double) { return Vec3::Zero(); });
  s.set_velocity(0, Vec3(0.1, 0.0, 0.0));
  s.set_velocity(1, Vec3(0.0, 0.03, 0.0));
  return s;
}

std::string temp_file(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "tidesurf_moved_rows";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace

TEST(MovedRows, MovingCountsGrainsDisplacedSinceThePreviousRecord) {
  DemSystem s = three_grains();
  MotionRecorder rec(s, 0.5);
  std::vector<MovedRow> rows{rec.record(s)};
  for (double t : {1.0, 2.0}) {
    s.advance_to(t);
    rows.push_back(rec.record(s));
  }
  s.set_velocity(0, Vec3::Zero());  // the mover stops; the creeper goes on
  s.advance_to(3.0);
  rows.push_back(rec.record(s));

  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].moving, 0);  // the start: no interval yet
  EXPECT_EQ(rows[0].moved, 0);
  EXPECT_EQ(rows[1].moving, 1);  // grain 0: 10 cm in the record interval
  EXPECT_EQ(rows[1].moved, 1);
  EXPECT_EQ(rows[2].moving, 1);
  EXPECT_EQ(rows[2].moved, 2);   // grain 1: 6 cm in all, 3 cm per interval: moved, not moving
  EXPECT_EQ(rows[3].moving, 0);  // grain 0 stopped: still moved, no longer moving
  EXPECT_EQ(rows[3].moved, 2);
  EXPECT_NEAR(rows[3].max_displacement, 0.2, 1e-3);  // grain 0: 0.1 m/s for 2 s (+- a step)
  EXPECT_NEAR(rows[2].t, 2.0, 1e-2);

  // A recorder built on a later state (a resumed run) takes that state as the previous record.
  MotionRecorder resumed(s, 0.5);
  s.set_velocity(0, Vec3(0.1, 0.0, 0.0));
  s.advance_to(4.0);
  const MovedRow r = resumed.record(s);
  EXPECT_EQ(r.moving, 1);
  EXPECT_EQ(r.moved, 2);
}

TEST(MovedRows, CsvRoundTripsAndOldFilesReadBack) {
  std::vector<MovedRow> rows(3);
  rows[0] = {0.0, 0, 0.0, 1e-3, 0};
  rows[1] = {60.0, 4, 0.12, 2.5e-3, 3};
  rows[2] = {120.0, 5, 0.2, 1e-3, -1};  // unknown moving count
  const std::string path = temp_file("new.csv");
  write_moved_csv(path, rows);
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t_s,moved_count,max_displacement_m,kinetic_energy_J,moving_count");
  const auto back = read_moved_csv(path);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[1].moved, 4);
  EXPECT_EQ(back[1].moving, 3);
  EXPECT_DOUBLE_EQ(back[1].max_displacement, 0.12);
  EXPECT_EQ(back[2].moving, -1);

  // A file (or an encounter checkpoint's rows) written before moving_count existed.
  const std::string old = temp_file("old.csv");
  std::ofstream(old) << "t_s,moved_count,max_displacement_m,kinetic_energy_J\n0,0,0,0.001\n60,2,0.09,0.002\n";
  const auto rows_old = read_moved_csv(old);
  ASSERT_EQ(rows_old.size(), 2u);
  EXPECT_EQ(rows_old[1].moved, 2);
  EXPECT_DOUBLE_EQ(rows_old[1].t, 60.0);
  EXPECT_EQ(rows_old[1].moving, -1);
  EXPECT_TRUE(moving_summary(rows_old).empty());  // unknown, so result.json leaves it out
}

TEST(MovedRows, SummaryGivesTheEarliestRecordWithTheMostGrainsMoving) {
  std::vector<MovedRow> rows(4);
  const long moving[] = {0, 2, 5, 5};
  for (int k = 0; k < 4; ++k) rows[k].t = 60.0 * k, rows[k].moving = moving[k];
  const auto s = moving_summary(rows);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].first, "peak_moving_count");
  EXPECT_EQ(s[0].second, 5.0);
  EXPECT_EQ(s[1].first, "peak_moving_t_s");
  EXPECT_EQ(s[1].second, 120.0);
  for (auto& r : rows) r.moving = 0;
  ASSERT_EQ(moving_summary(rows).size(), 1u);  // nothing moved: no time to give
}

// The progress lines of a long patch: one per 5 % crossed (not per call), naming the patch,
// the percentage and the stage, with a time left; a patch resumed part-way reports from there.
TEST(PatchProgress, OneLinePerStepCrossedWithStageAndTimeLeft) {
  std::vector<std::string> lines;
  auto progress = progress_every(5.0, "random_5/patch_2002", [&](const std::string& l) { lines.push_back(l); });
  for (double f : {0.0, 0.01, 0.049, 0.05, 0.051, 0.07, 0.12, 0.5, 1.0}) progress(f, f < 0.33 ? "tilt" : "encounter");
  ASSERT_EQ(lines.size(), 4u);  // at 0.05, 0.12, 0.5 and 1.0; none at the start, 0.01, 0.049, 0.051, 0.07
  EXPECT_EQ(lines[0].rfind("random_5/patch_2002: 5 % (tilt), ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("min left"), std::string::npos) << lines[0];
  EXPECT_EQ(lines[1].rfind("random_5/patch_2002: 12 % (tilt)", 0), 0u) << lines[1];
  EXPECT_EQ(lines[2].rfind("random_5/patch_2002: 50 % (encounter)", 0), 0u) << lines[2];
  EXPECT_NE(lines.back().find("~0 min left"), std::string::npos) << lines.back();

  std::vector<std::string> resumed;
  auto again = progress_every(5.0, "p", [&](const std::string& l) { resumed.push_back(l); });
  again(0.62, "encounter");  // the first call of a resumed patch: its starting point, no line
  EXPECT_TRUE(resumed.empty());
  again(0.66, "encounter");
  ASSERT_EQ(resumed.size(), 1u);
  EXPECT_EQ(resumed[0].rfind("p: 66 % (encounter)", 0), 0u) << resumed[0];
}
