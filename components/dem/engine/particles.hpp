// Sphere state in structure-of-arrays storage: the hot loops stream plain arrays.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tidesurf::dem {

struct Particles {
  // Positions (m). x, y are wrapped into [0, L) at every neighbour-list rebuild; between
  // rebuilds they may lie up to skin/2 outside. `ix`, `iy` count the wraps, so the unwrapped
  // position is x + ix Lx (see DemSystem::unwrapped_position).
  std::vector<double> x, y, z;
  std::vector<double> vx, vy, vz;  ///< m/s
  std::vector<double> wx, wy, wz;  ///< rad/s, spin
  std::vector<double> fx, fy, fz;  ///< N, contact force at the current time (without m g)
  std::vector<double> tx, ty, tz;  ///< N m, total torque at the current time
  std::vector<double> radius;      ///< m
  std::vector<double> mass;        ///< kg
  std::vector<double> inertia;     ///< kg m^2, 2/5 m R^2 (solid sphere)
  std::vector<std::int64_t> ix, iy;  ///< periodic image counters
  std::vector<std::uint8_t> lofted;  ///< 1 once the particle rose above the ceiling
  /// 1 for a particle of the frozen substrate (DemSystem::freeze_below): held fixed, still an
  /// obstacle to the others, never integrated; pairs of two frozen particles are not listed.
  std::vector<std::uint8_t> frozen;

  std::size_t size() const { return x.size(); }
  std::size_t lofted_count() const { return count(lofted); }
  std::size_t frozen_count() const { return count(frozen); }

  void resize(std::size_t n) {
    for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz,
                    &radius, &mass, &inertia})
      v->assign(n, 0.0);
    ix.assign(n, 0);
    iy.assign(n, 0);
    lofted.assign(n, 0);
    frozen.assign(n, 0);
  }

 private:
  static std::size_t count(const std::vector<std::uint8_t>& flags) {
    std::size_t c = 0;
    for (auto f : flags) c += f;
    return c;
  }
};

}  // namespace tidesurf::dem
