#include "components/dem/patch/rubble_pile.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "components/dem/patch/bed_builder.hpp"

namespace tidesurf::dem {

namespace {

Vec3 centre_of_mass(const DemSystem& s) {
  Vec3 c = Vec3::Zero();
  double m = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    c += s.mass(k) * s.unwrapped_position(k);
    m += s.mass(k);
  }
  return c / m;
}

/// Indices of the `n` grains nearest `c` (ties by index), nearest first.
std::vector<std::size_t> nearest(const std::vector<Vec3>& pos, const Vec3& c, std::size_t n) {
  std::vector<std::size_t> idx(pos.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    return (pos[a] - c).squaredNorm() < (pos[b] - c).squaredNorm();
  });
  idx.resize(std::min(n, idx.size()));
  return idx;
}

}  // namespace

DemSystem build_rubble_pile(const DemParams& contact, const RadiusSampler& sample, double grain_density,
                            const RubblePileSpec& spec, std::uint64_t seed, PileReport* report,
                            const std::function<void(const std::string&)>& progress) {
  if (spec.count < 2 || !(spec.cloud_fraction > 0 && spec.cloud_fraction < 0.35) || !(spec.G > 0))
    throw std::invalid_argument("RubblePileSpec: need count >= 2, cloud_fraction in (0, 0.35), G > 0");
  // A random cube, then the spec.count grains nearest its centre: a random sphere (the cube
  // holds 6/pi as many grains, with some to spare).
  const std::vector<double> all_radii =
      sample(static_cast<std::size_t>(std::ceil(1.05 * 6.0 / constants::pi * spec.count)));
  double vol = 0, rmax = 0;
  for (double r : all_radii) {
    vol += 4.0 / 3.0 * constants::pi * r * r * r;
    rmax = std::max(rmax, r);
  }
  const double L = std::cbrt(vol / spec.cloud_fraction);
  double H = 0;
  const std::vector<Vec3> cube_pos = place_in_column(all_radii, L, L, spec.cloud_fraction, seed, &H);
  const std::vector<std::size_t> keep = nearest(cube_pos, Vec3(0.5 * L, 0.5 * L, 0.5 * H), spec.count);
  const double cloud_radius = (cube_pos[keep.back()] - Vec3(0.5 * L, 0.5 * L, 0.5 * H)).norm() + rmax;
  // Four cloud radii of periodic box: the pile never meets its images.
  DemParams p = contact;
  p.floor = false;
  p.Lx = p.Ly = 4.0 * cloud_radius;
  p.ceiling = 1e9;
  std::vector<double> radii;
  std::vector<Vec3> pos;
  for (std::size_t k : keep) {
    radii.push_back(all_radii[k]);
    pos.push_back(cube_pos[k] - Vec3(0.5 * L, 0.5 * L, 0.5 * H) + Vec3(0.5 * p.Lx, 0.5 * p.Ly, 2.0 * cloud_radius));
  }
  DemSystem s(p, radii, pos, grain_density);
  s.sort_spatially();
  SelfGravityOptions g;
  g.mode = SelfGravityMode::radial;
  g.G = spec.G;
  s.set_self_gravity(g);

  double M = 0, solid = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    M += s.mass(k);
    solid += 4.0 / 3.0 * constants::pi * std::pow(s.radius(k), 3);
  }
  const double rho_cloud = M / (4.0 / 3.0 * constants::pi * std::pow(cloud_radius, 3));
  const double t_ff = std::sqrt(3.0 * constants::pi / (32.0 * spec.G * rho_cloud));
  // The pile's radius at 60 % packing, for the rest level's surface gravity.
  const double r_pile = std::cbrt(solid / 0.6 / (4.0 / 3.0 * constants::pi));
  const double g_surface = spec.G * M / (r_pile * r_pile);
  const double ke_rest = spec.rest_ke * M * g_surface * s.constants().r_min;
  const double t0 = s.time(), t_min = spec.min_free_fall_times * t_ff, t_max = spec.max_free_fall_times * t_ff;
  double ke = 0, max_overlap = 0;
  while (true) {
    s.advance_to(s.time() + 0.05 * t_ff);
    ke = s.kinetic_energy();
    max_overlap = std::max(max_overlap, s.max_overlap_ratio());
    const double t = s.time() - t0;
    if (progress) {
      std::ostringstream m;
      m.precision(3);
      m << "rubble pile: " << t / t_ff << " free-fall times of at most " << spec.max_free_fall_times
        << ", KE " << ke / ke_rest << "x the rest level, largest overlap " << max_overlap << " R";
      progress(m.str());
    }
    if ((t >= t_min && ke < ke_rest) || t >= t_max) break;
  }
  if (report) {
    const Vec3 c = centre_of_mass(s);
    std::vector<std::pair<double, double>> rm;  // (distance, mass)
    for (std::size_t k = 0; k < s.size(); ++k) rm.push_back({(s.unwrapped_position(k) - c).norm(), s.mass(k)});
    std::sort(rm.begin(), rm.end());
    double acc = 0;
    report->radius = rm.back().first;
    for (const auto& [r, m] : rm) {
      acc += m;
      if (acc >= 0.95 * M) {
        report->radius = r;
        break;
      }
    }
    // Solid fraction inside half the radius: grains counted by centre (the shell's edge
    // effect averages out over hundreds of grains).
    double v_in = 0;
    const double half = 0.5 * report->radius;
    for (std::size_t k = 0; k < s.size(); ++k)
      if ((s.unwrapped_position(k) - c).norm() < half) v_in += 4.0 / 3.0 * constants::pi * std::pow(s.radius(k), 3);
    report->packing_fraction = v_in / (4.0 / 3.0 * constants::pi * half * half * half);
    report->grains = s.size();
    report->surface_gravity = spec.G * M / (report->radius * report->radius);
    report->free_fall_time = t_ff;
    report->simulated_time = s.time() - t0;
    report->rest_ratio = ke / ke_rest;
    report->max_overlap = max_overlap;
    report->steps = s.steps_taken();
  }
  return s;
}

namespace {
/// The `count` grains nearest the mid-plane, less those dropped at the sides, at most `keep`.
CarvedPatch carve_window(const DemSystem& pile, double side, std::size_t count, std::size_t keep);
}

CarvedPatch carve_patch(const DemSystem& pile, double side, std::size_t count) {
  if (!(side > 0) || count == 0) throw std::invalid_argument("carve_patch: need side > 0 and count > 0");
  // Widen the window by the grains dropped at the sides until `count` remain.
  std::size_t window = count;
  for (int attempt = 0; attempt < 20; ++attempt) {
    CarvedPatch c = carve_window(pile, side, window, count);
    if (c.radii.size() >= count) return c;
    window += count - c.radii.size();
  }
  throw std::invalid_argument("carve_patch: could not keep " + std::to_string(count) +
                              " grains in the " + std::to_string(side) + " m column");
}

namespace {
CarvedPatch carve_window(const DemSystem& pile, double side, std::size_t count, std::size_t keep) {
  const Vec3 c = centre_of_mass(pile);
  std::vector<Vec3> in_column;
  std::vector<double> r_column;
  for (std::size_t k = 0; k < pile.size(); ++k) {
    const Vec3 u = pile.unwrapped_position(k) - c;
    if (std::fabs(u.x()) < 0.5 * side && std::fabs(u.y()) < 0.5 * side) {
      in_column.push_back(u);
      r_column.push_back(pile.radius(k));
    }
  }
  // The window about the mid-plane: the `count` grains of the column with the smallest |z|.
  std::vector<std::size_t> idx(in_column.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    return std::fabs(in_column[a].z()) < std::fabs(in_column[b].z());
  });
  if (idx.size() < count)
    throw std::invalid_argument("carve_patch: the " + std::to_string(side) + " m column through the pile holds " +
                                std::to_string(idx.size()) + " grains, fewer than the " + std::to_string(count) +
                                " asked for: build a larger pile or carve a narrower column");
  idx.resize(count);
  CarvedPatch out;
  double zlo = 1e300, zhi = -1e300, rmax = 0;
  for (std::size_t k : idx) {
    zlo = std::min(zlo, in_column[k].z() - r_column[k]);
    zhi = std::max(zhi, in_column[k].z() + r_column[k]);
    rmax = std::max(rmax, r_column[k]);
  }
  // The window must lie inside the pile: no grain of the window may be near the pile's outer
  // surface (a column reaching past the pile would carve its curved edge instead of its bulk).
  double pile_radius = 0;
  for (std::size_t k = 0; k < pile.size(); ++k)
    pile_radius = std::max(pile_radius, (pile.unwrapped_position(k) - c).norm());
  const double corner = std::sqrt(0.5 * side * side + std::max(zlo * zlo, zhi * zhi));
  if (corner > pile_radius - 2.0 * rmax)
    throw std::invalid_argument("carve_patch: the window's corners (" + std::to_string(corner) +
                                " m from the centre) reach the pile's surface layer (radius " +
                                std::to_string(pile_radius) + " m): build a larger pile or carve a narrower column");
  std::vector<Vec3> pos;
  std::vector<double> rad;
  for (std::size_t k : idx) {
    pos.push_back(Vec3(in_column[k].x() + 0.5 * side, in_column[k].y() + 0.5 * side, in_column[k].z() - zlo));
    rad.push_back(r_column[k]);
  }
  // Grains that meet through a periodic side were not neighbours in the pile: drop the smaller.
  std::vector<char> drop(pos.size(), 0);
  for (std::size_t a = 0; a < pos.size(); ++a) {
    if (drop[a]) continue;
    for (std::size_t b = a + 1; b < pos.size(); ++b) {
      if (drop[b]) continue;
      Vec3 d = pos[b] - pos[a];
      const bool wraps = std::fabs(d.x()) > 0.5 * side || std::fabs(d.y()) > 0.5 * side;
      if (!wraps) continue;
      d.x() -= side * std::round(d.x() / side);
      d.y() -= side * std::round(d.y() / side);
      const double ov = rad[a] + rad[b] - d.norm();
      if (ov > 0.01 * std::min(rad[a], rad[b])) {
        if (rad[a] < rad[b]) {
          drop[a] = 1;
          break;
        }
        drop[b] = 1;
      }
    }
  }
  for (std::size_t k = 0; k < pos.size(); ++k) {
    if (drop[k]) {
      ++out.dropped;
      continue;
    }
    if (out.radii.size() == keep) break;  // in window order: the ones farthest from mid-plane go
    out.positions.push_back(pos[k]);
    out.radii.push_back(rad[k]);
  }
  // Lay the window on the plane: the lowest remaining grain touches z = 0.
  double bottom = 1e300;
  for (std::size_t k = 0; k < out.positions.size(); ++k) bottom = std::min(bottom, out.positions[k].z() - out.radii[k]);
  for (Vec3& q : out.positions) q.z() -= bottom;
  out.depth = zhi - zlo;
  return out;
}
}  // namespace

}  // namespace tidesurf::dem
