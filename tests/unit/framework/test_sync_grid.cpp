// framework/sync_grid.hpp: the one sync-time grid (runner and attitude shooting).
#include <gtest/gtest.h>

#include <limits>

#include "framework/sync_grid.hpp"

using namespace tidesurf;

TEST(SyncGrid, ExactMultiplesAreNotOneIntervalLonger) {
  // 0.3 / 0.1 = 2.9999999999999996 in binary64 and 6 h / 60 s = 360 exactly: both whole.
  EXPECT_EQ(SyncGrid(0.0, 0.3, 0.1).intervals(), 3);
  EXPECT_EQ(SyncGrid(-10800.0, 10800.0, 60.0).intervals(), 360);
  EXPECT_EQ(SyncGrid(0.0, 1.0, 0.1).intervals(), 10);
}

TEST(SyncGrid, PointsAreStartPlusKSyncAndTheLastIsStop) {
  const SyncGrid g(-10800.0, 10830.0, 60.0);  // 361 intervals, the last one 30 s
  ASSERT_EQ(g.intervals(), 361);
  EXPECT_EQ(g.time(0), -10800.0);
  for (long k = 0; k < g.intervals(); ++k) EXPECT_EQ(g.time(k), -10800.0 + double(k) * 60.0) << k;
  EXPECT_EQ(g.time(361), 10830.0);
  EXPECT_EQ(g.time(360), 10800.0);
}

TEST(SyncGrid, EmptyWindowNoSyncAndOverflow) {
  EXPECT_EQ(SyncGrid(5.0, 5.0, 1.0).intervals(), 0);
  EXPECT_EQ(SyncGrid(5.0, 4.0, 1.0).intervals(), 0);
  const SyncGrid whole(0.0, 7.0, 0.0);  // sync 0: one interval over the window
  EXPECT_EQ(whole.intervals(), 1);
  EXPECT_EQ(whole.time(1), 7.0);
  EXPECT_EQ(SyncGrid(0.0, 1e300, 1e-300).intervals(), std::numeric_limits<long>::max());
  EXPECT_EQ(SyncGrid(0.0, 0.5, 1.0).intervals(), 1);  // shorter than one sync: one interval
}
