// The active-set thresholds the bench tools compare with the full computation (patch_validation's
// "active" and "active_fine" variants, failure_angle's sleep=coarse|fine, active_energy): one
// definition, so the tools' rows are about the same shortcut.
#pragma once

#include "components/dem/engine/dem_system.hpp"

namespace tidesurf::bench {

/// Asleep below `speed` m/s and `rest` |g| of imbalance at 5 checks 10 steps apart, woken
/// above `wake` |g|.
inline dem::ActiveSet sleeping(double rest, double wake, double speed = 1e-7) {
  dem::ActiveSet a;
  a.sleep_speed = speed;
  a.sleep_acceleration = rest;
  a.wake_acceleration = wake;
  a.sleep_checks = 5;
  a.check_interval = 10;
  return a;
}
/// "coarse": 5e-4 / 2e-3 |g| (the drive wakes a grain after 0.11 deg of change), the thresholds
/// that became dem.patch's default (dem::validated_active_set).
inline dem::ActiveSet sleeping_coarse() { return dem::validated_active_set(); }
/// "fine": five times finer, 1e-4 / 4e-4 |g| (0.023 deg).
inline dem::ActiveSet sleeping_fine() { return sleeping(1e-4, 4e-4); }

}  // namespace tidesurf::bench
