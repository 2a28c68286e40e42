#include "components/dem/patch/resurfaced_area.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "framework/errors.hpp"

namespace tidesurf {

namespace {

constexpr double kPi = constants::pi;

double wrap(double x, double L) { return x - L * std::floor(x / L); }
double min_image(double dx, double L) { return dx - L * std::round(dx / L); }

void check_box(const PatchBox& box, const char* who) {
  if (!(box.lx > 0.0) || !(box.ly > 0.0) || !std::isfinite(box.lx) || !std::isfinite(box.ly))
    throw RunError(std::string(who) + ": patch box " + std::to_string(box.lx) + " x " +
                   std::to_string(box.ly) + " m is not valid (both sides must be finite and > 0)");
}

void check_sizes(std::size_t n, std::size_t m, const char* who, const char* what) {
  if (n != m)
    throw RunError(std::string(who) + ": " + what + " has " + std::to_string(m) +
                   " entries, expected one per particle (" + std::to_string(n) + ")");
}

void check_radius(const std::vector<double>& radius, const char* who) {
  for (std::size_t i = 0; i < radius.size(); ++i)
    if (!(radius[i] > 0.0) || !std::isfinite(radius[i]))
      throw RunError(std::string(who) + ": particle " + std::to_string(i) + " has radius " +
                     std::to_string(radius[i]) + " m (must be finite and > 0)");
}

void check_finite(const std::vector<Vec3>& v, const char* who, const char* what) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!v[i].allFinite())
      throw RunError(std::string(who) + ": " + what + " of particle " + std::to_string(i) +
                     " is not finite");
}

/// Uniform bucket grid over the patch plane for "which discs are near this point" queries.
/// Cells are at least `h` wide, so two discs that overlap (centres closer than
/// R_i + R_j <= h) sit in the same or adjacent cells.
class CellGrid {
 public:
  CellGrid(const std::vector<double>& xs, const std::vector<double>& ys,
           const std::vector<double>& extra_x, const std::vector<double>& extra_y, double h,
           const PatchBox& box)
      : periodic_(box.periodic) {
    if (periodic_) {
      x0_ = y0_ = 0.0;
      nx_ = std::max(1, static_cast<int>(std::floor(box.lx / h)));
      ny_ = std::max(1, static_cast<int>(std::floor(box.ly / h)));
      wx_ = box.lx / nx_;
      wy_ = box.ly / ny_;
      lx_ = box.lx;
      ly_ = box.ly;
    } else {
      // Bounding box of every point that is stored or queried.
      double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
      auto grow = [&](const std::vector<double>& a, const std::vector<double>& b) {
        for (std::size_t i = 0; i < a.size(); ++i) {
          xmin = std::min(xmin, a[i]);
          xmax = std::max(xmax, a[i]);
          ymin = std::min(ymin, b[i]);
          ymax = std::max(ymax, b[i]);
        }
      };
      grow(xs, ys);
      grow(extra_x, extra_y);
      if (!(xmin <= xmax)) xmin = xmax = ymin = ymax = 0.0;
      x0_ = xmin;
      y0_ = ymin;
      wx_ = wy_ = h;
      // Cap the grid: a few stray far-away particles must not allocate millions of cells.
      nx_ = std::min(4096, static_cast<int>(std::floor((xmax - xmin) / h)) + 1);
      ny_ = std::min(4096, static_cast<int>(std::floor((ymax - ymin) / h)) + 1);
      wx_ = std::max(h, (xmax - xmin) / nx_ * (1.0 + 1e-12));
      wy_ = std::max(h, (ymax - ymin) / ny_ * (1.0 + 1e-12));
    }
    // Counting sort of the stored points into cells.
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    std::vector<int> cell(xs.size());
    for (std::size_t i = 0; i < xs.size(); ++i) {
      cell[i] = index(cx(xs[i]), cy(ys[i]));
      ++start_[cell[i] + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(xs.size());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < xs.size(); ++i) items_[fill[cell[i]]++] = static_cast<int>(i);
  }

  /// Calls f(j) for every stored point in the 3 x 3 cells around (x, y), each point once.
  template <class F>
  void for_near(double x, double y, F&& f) const {
    const int ix = cx(x), iy = cy(y);
    int xs[3], ys[3], nxs = 0, nys = 0;
    for (int d = -1; d <= 1; ++d) {
      int a = ix + d, b = iy + d;
      if (periodic_) {
        a = (a % nx_ + nx_) % nx_;
        b = (b % ny_ + ny_) % ny_;
      }
      if (a >= 0 && a < nx_ && std::find(xs, xs + nxs, a) == xs + nxs) xs[nxs++] = a;
      if (b >= 0 && b < ny_ && std::find(ys, ys + nys, b) == ys + nys) ys[nys++] = b;
    }
    for (int p = 0; p < nxs; ++p)
      for (int q = 0; q < nys; ++q) {
        const int c = index(xs[p], ys[q]);
        for (int k = start_[c]; k < start_[c + 1]; ++k) f(items_[k]);
      }
  }

 private:
  int cx(double x) const {
    const double u = periodic_ ? wrap(x, lx_) : x - x0_;
    return std::clamp(static_cast<int>(std::floor(u / wx_)), 0, nx_ - 1);
  }
  int cy(double y) const {
    const double u = periodic_ ? wrap(y, ly_) : y - y0_;
    return std::clamp(static_cast<int>(std::floor(u / wy_)), 0, ny_ - 1);
  }
  int index(int a, int b) const { return b * nx_ + a; }

  bool periodic_;
  double x0_ = 0, y0_ = 0, wx_ = 1, wy_ = 1, lx_ = 1, ly_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_, items_;
};

}  // namespace

double disc_overlap_area(double r1, double r2, double s) {
  s = std::abs(s);
  if (s >= r1 + r2) return 0.0;
  const double rmin = std::min(r1, r2);
  if (s <= std::abs(r1 - r2)) return kPi * rmin * rmin;
  // Two circular segments; the clamps guard acos against rounding just outside [-1, 1].
  const double a1 = std::clamp((s * s + r1 * r1 - r2 * r2) / (2.0 * s * r1), -1.0, 1.0);
  const double a2 = std::clamp((s * s + r2 * r2 - r1 * r1) / (2.0 * s * r2), -1.0, 1.0);
  const double k = (-s + r1 + r2) * (s + r1 - r2) * (s - r1 + r2) * (s + r1 + r2);
  return r1 * r1 * std::acos(a1) + r2 * r2 * std::acos(a2) - 0.5 * std::sqrt(std::max(0.0, k));
}

namespace {

// Green's theorem: the counter-clockwise arc of circle c from angle a to b contributes
// 1/2 \oint (x dy - y dx) to the area it bounds.
double arc_area_term(const Disc& c, double a, double b) {
  return 0.5 * (c.r * c.r * (b - a) + c.r * (c.x * (std::sin(b) - std::sin(a)) - c.y * (std::cos(b) - std::cos(a))));
}

using Arcs = std::vector<std::pair<double, double>>;  // angle intervals on a circle, in [0, 2 pi]

// The arc of circle c inside disc q, appended to `out` (split at angle 0 if it wraps).
// Returns false when c lies wholly inside q.
bool arc_inside(const Disc& c, const Disc& q, Arcs& out) {
  const double dx = q.x - c.x, dy = q.y - c.y, s = std::hypot(dx, dy);
  if (s + c.r <= q.r) return false;                       // c inside q: all of it
  if (s >= c.r + q.r || s + q.r <= c.r) return true;      // apart, or q inside c: none of it
  const double base = std::atan2(dy, dx);
  const double half = std::acos(std::clamp((c.r * c.r + s * s - q.r * q.r) / (2.0 * c.r * s), -1.0, 1.0));
  double lo = base - half - 2.0 * kPi * std::floor((base - half) / (2.0 * kPi));
  const double hi = lo + 2.0 * half;
  if (hi <= 2.0 * kPi) {
    out.emplace_back(lo, hi);
  } else {
    out.emplace_back(lo, 2.0 * kPi);
    out.emplace_back(0.0, hi - 2.0 * kPi);
  }
  return true;
}

// Sorted, disjoint union of the intervals.
Arcs merged(Arcs a) {
  std::sort(a.begin(), a.end());
  Arcs out;
  for (const auto& iv : a) {
    if (!out.empty() && iv.first <= out.back().second)
      out.back().second = std::max(out.back().second, iv.second);
    else
      out.push_back(iv);
  }
  return out;
}

double arcs_area_term(const Disc& c, const Arcs& arcs) {
  double sum = 0.0;
  for (const auto& [lo, hi] : arcs) sum += arc_area_term(c, lo, hi);
  return sum;
}

// The parts of `keep` (sorted, disjoint) outside `cut` (sorted, disjoint).
Arcs minus(const Arcs& keep, const Arcs& cut) {
  Arcs out;
  for (auto [lo, hi] : keep) {
    for (const auto& [clo, chi] : cut) {
      if (chi <= lo || clo >= hi) continue;
      if (clo > lo) out.emplace_back(lo, clo);
      lo = std::max(lo, chi);
      if (lo >= hi) break;
    }
    if (lo < hi) out.emplace_back(lo, hi);
  }
  return out;
}

}  // namespace

double disc_area_covered_by_union(const Disc& a_in, const std::vector<Disc>& others) {
  // In a frame centred on a (Green's theorem sums terms of order r x; small x keeps them
  // from cancelling). The discs that reach into a, each once; one that contains a covers all.
  const Disc a{0.0, 0.0, a_in.r};
  std::vector<Disc> local;
  local.reserve(others.size());
  for (const Disc& o_in : others) {
    const Disc o{o_in.x - a_in.x, o_in.y - a_in.y, o_in.r};
    const double s = std::hypot(o.x, o.y);
    if (s >= a.r + o.r) continue;
    if (s + a.r <= o.r) return kPi * a.r * a.r;
    const bool twin = std::any_of(local.begin(), local.end(), [&](const Disc& q) {
      return q.x == o.x && q.y == o.y && q.r == o.r;
    });
    if (!twin) local.push_back(o);
  }
  if (local.empty()) return 0.0;
  std::vector<const Disc*> near;
  for (const Disc& o : local) near.push_back(&o);
  // The boundary of a ∩ (union of near), counter-clockwise: the arcs of a inside some other
  // disc, and the arcs of each other disc inside a and outside all the rest.
  Arcs on_a;
  for (const Disc* q : near) arc_inside(a, *q, on_a);
  double area = arcs_area_term(a, merged(on_a));
  const Arcs whole{{0.0, 2.0 * kPi}};
  for (const Disc* o : near) {
    Arcs in_a;
    if (!arc_inside(*o, a, in_a)) in_a = whole;  // o inside a: all of its circle
    Arcs cover;
    bool buried = false;
    for (const Disc* q : near)
      if (q != o && !arc_inside(*o, *q, cover)) buried = true;  // o inside another disc
    if (!buried) area += arcs_area_term(*o, minus(merged(in_a), merged(cover)));
  }
  return std::clamp(area, 0.0, kPi * a.r * a.r);
}

double revealed_sphere_area(double radius, double distance) {
  const double phi = std::min(std::abs(distance) / radius, kPi);
  return 0.5 * kPi * radius * radius * (1.0 - std::cos(phi));
}

double uncovered_area(double radius, double distance) {
  return kPi * radius * radius * std::min(1.0, std::abs(distance) / (2.0 * radius));
}

std::vector<std::uint8_t> top_layer_flags(const std::vector<double>& radius,
                                          const std::vector<Vec3>& initial_position,
                                          const PatchBox& box, const TopLayerOptions& opt) {
  const char* who = "top_layer_flags";
  check_sizes(radius.size(), initial_position.size(), who, "initial_position");
  check_radius(radius, who);
  check_finite(initial_position, who, "initial position");
  check_box(box, who);
  if (!(opt.depth_factor > 0.0) || !std::isfinite(opt.depth_factor))
    throw RunError(std::string(who) + ": depth_factor " + std::to_string(opt.depth_factor) +
                   " is not valid (must be finite and > 0; the seed uses 3)");
  const std::size_t n = radius.size();
  std::vector<std::uint8_t> top(n, 0);
  if (n == 0) return top;
  const double r_max =
      opt.r_max > 0.0 ? opt.r_max : *std::max_element(radius.begin(), radius.end());
  const double depth = opt.depth_factor * r_max;

  if (!opt.per_column) {
    double h = -INFINITY;
    for (std::size_t i = 0; i < n; ++i) h = std::max(h, initial_position[i].z() + radius[i]);
    for (std::size_t i = 0; i < n; ++i) top[i] = initial_position[i].z() >= h - depth;
    return top;
  }
  // Columns of side >= c: in a periodic box an integer number of them spans each side (so
  // a column never straddles the seam); otherwise they start at the lowest centre.
  const double c = opt.column_size > 0.0 ? opt.column_size : 4.0 * r_max;
  double x0 = 0.0, y0 = 0.0, wx = c, wy = c;
  long nx = 0, ny = 0;  // ny only bounds the periodic case
  if (box.periodic) {
    nx = std::max(1L, static_cast<long>(std::floor(box.lx / c)));
    ny = std::max(1L, static_cast<long>(std::floor(box.ly / c)));
    wx = box.lx / static_cast<double>(nx);
    wy = box.ly / static_cast<double>(ny);
  } else {
    x0 = y0 = INFINITY;
    double x1 = -INFINITY;
    for (const auto& p : initial_position) {
      x0 = std::min(x0, p.x());
      y0 = std::min(y0, p.y());
      x1 = std::max(x1, p.x());
    }
    nx = static_cast<long>(std::floor((x1 - x0) / c)) + 1;
  }
  std::vector<std::pair<long, std::size_t>> keyed(n);  // (column, particle)
  for (std::size_t i = 0; i < n; ++i) {
    double u = initial_position[i].x() - x0, v = initial_position[i].y() - y0;
    if (box.periodic) {
      u = wrap(u, box.lx);
      v = wrap(v, box.ly);
    }
    const long a = std::min(nx - 1, static_cast<long>(std::floor(u / wx)));
    long b = static_cast<long>(std::floor(v / wy));
    if (box.periodic) b = std::min(ny - 1, b);
    keyed[i] = {b * nx + a, i};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<double> height(n, -INFINITY);  // surface height of each particle's column
  for (std::size_t s = 0; s < n;) {
    std::size_t e = s;
    double h = -INFINITY;
    for (; e < n && keyed[e].first == keyed[s].first; ++e) {
      const std::size_t i = keyed[e].second;
      h = std::max(h, initial_position[i].z() + radius[i]);
    }
    for (std::size_t k = s; k < e; ++k) height[keyed[k].second] = h;
    s = e;
  }
  for (std::size_t i = 0; i < n; ++i) top[i] = initial_position[i].z() >= height[i] - depth;
  return top;
}

std::vector<std::uint8_t> moved_flags(const std::vector<double>& radius,
                                      const std::vector<Vec3>& displacement, double threshold) {
  const char* who = "moved_flags";
  check_sizes(radius.size(), displacement.size(), who, "displacement");
  check_radius(radius, who);
  check_finite(displacement, who, "displacement");
  if (!(threshold >= 0.0) || !std::isfinite(threshold))
    throw RunError(std::string(who) + ": threshold " + std::to_string(threshold) +
                   " is not valid (must be finite and >= 0, in particle radii; default 0.5)");
  std::vector<std::uint8_t> moved(radius.size(), 0);
  for (std::size_t i = 0; i < radius.size(); ++i)
    moved[i] = displacement[i].norm() > threshold * radius[i];
  return moved;
}

std::vector<Vec3> displacements(const std::vector<Vec3>& initial, const std::vector<Vec3>& final_,
                                const PatchBox& box, bool wrapped) {
  const char* who = "displacements";
  check_sizes(initial.size(), final_.size(), who, "final positions");
  check_box(box, who);
  std::vector<Vec3> d(initial.size());
  for (std::size_t i = 0; i < initial.size(); ++i) {
    d[i] = final_[i] - initial[i];
    if (wrapped && box.periodic) {
      d[i].x() = min_image(d[i].x(), box.lx);
      d[i].y() = min_image(d[i].y(), box.ly);
    }
  }
  return d;
}

ResurfacedArea resurfaced_area(const std::vector<double>& radius,
                               const std::vector<Vec3>& initial_position,
                               const std::vector<Vec3>& displacement,
                               const std::vector<std::uint8_t>& in_top_layer,
                               const std::vector<std::uint8_t>& moved, const PatchBox& box) {
  const char* who = "resurfaced_area";
  const std::size_t n = radius.size();
  check_sizes(n, initial_position.size(), who, "initial_position");
  check_sizes(n, displacement.size(), who, "displacement");
  check_sizes(n, in_top_layer.size(), who, "in_top_layer");
  check_sizes(n, moved.size(), who, "moved");
  check_radius(radius, who);
  check_finite(initial_position, who, "initial position");
  check_finite(displacement, who, "displacement");
  check_box(box, who);

  ResurfacedArea out;
  out.patch_area_m2 = box.area();
  out.per_particle_m2.assign(n, 0.0);

  // Counted particles, as plain arrays: initial and final footprint centres.
  std::vector<std::size_t> id;
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    out.n_top += in_top_layer[i] != 0;
    out.n_moved += moved[i] != 0;
    if (in_top_layer[i] && moved[i]) {
      id.push_back(i);
      r_max = std::max(r_max, radius[i]);
    }
  }
  out.n_counted = id.size();
  if (id.empty()) return out;
  if (box.periodic && 4.0 * r_max > std::min(box.lx, box.ly))
    throw RunError(std::string(who) + ": largest moved radius " + std::to_string(r_max) +
                   " m is too large for the periodic box " + std::to_string(box.lx) + " x " +
                   std::to_string(box.ly) + " m (need 4 R_max <= min(Lx, Ly) so that each pair "
                   "overlaps through one periodic image at most)");
  const std::size_t m = id.size();
  std::vector<double> r(m), x0(m), y0(m), x1(m), y1(m), dist(m);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = id[k];
    r[k] = radius[i];
    x0[k] = initial_position[i].x();
    y0[k] = initial_position[i].y();
    x1[k] = x0[k] + displacement[i].x();
    y1[k] = y0[k] + displacement[i].y();
    dist[k] = displacement[i].norm();
  }
  // Final footprints in a bucket grid; queried at the initial footprints.
  const CellGrid finals(x1, y1, x0, y0, 2.0 * r_max, box);
  for (std::size_t k = 0; k < m; ++k) {
    const double a_sph = revealed_sphere_area(r[k], dist[k]);
    const double a_u = uncovered_area(r[k], dist[k]);
    double lens = 0.0;
    finals.for_near(x0[k], y0[k], [&](int j) {
      if (static_cast<std::size_t>(j) == k) return;  // a grain never re-covers its own footprint
      double dx = x0[k] - x1[j], dy = y0[k] - y1[j];
      if (box.periodic) {
        dx = min_image(dx, box.lx);
        dy = min_image(dy, box.ly);
      }
      lens += disc_overlap_area(r[k], r[j], std::hypot(dx, dy));
    });
    const double c = std::min(a_u, lens);
    out.sphere_m2 += a_sph;
    out.uncovered_m2 += a_u;
    out.recovered_m2 += c;
    out.per_particle_m2[id[k]] = a_sph + a_u - c;
  }
  out.total_m2 = out.sphere_m2 + out.uncovered_m2 - out.recovered_m2;

  // Exact footprints: the union of the initial discs minus the union of the final ones, cut
  // into disjoint pieces, piece k = I_k minus (every F_j and every I_l with l < k).
  std::vector<double> cx(x1), cy(y1);  // points 0..m-1 final, m..2m-1 initial footprints
  cx.insert(cx.end(), x0.begin(), x0.end());
  cy.insert(cy.end(), y0.begin(), y0.end());
  const CellGrid discs(cx, cy, {}, {}, 2.0 * r_max, box);
  std::vector<Disc> cover;
  for (std::size_t k = 0; k < m; ++k) {
    cover.clear();
    discs.for_near(x0[k], y0[k], [&](int p) {
      const std::size_t j = static_cast<std::size_t>(p) % m;
      if (static_cast<std::size_t>(p) >= m && j >= k) return;  // initial discs: only earlier ones
      double dx = cx[p] - x0[k], dy = cy[p] - y0[k];
      if (box.periodic) {
        dx = min_image(dx, box.lx);
        dy = min_image(dy, box.ly);
      }
      cover.push_back(Disc{x0[k] + dx, y0[k] + dy, r[j]});
    });
    out.bare_union_m2 += kPi * r[k] * r[k] - disc_area_covered_by_union(Disc{x0[k], y0[k], r[k]}, cover);
  }
  out.total_union_m2 = out.sphere_m2 + out.bare_union_m2;
  out.percent = 100.0 * out.total_m2 / out.patch_area_m2;
  return out;
}

std::vector<ResurfacedArea> resurfaced_area_series(const std::vector<double>& radius,
                                                   const std::vector<std::vector<Vec3>>& frames,
                                                   const std::vector<std::uint8_t>& in_top_layer,
                                                   const PatchBox& box, double threshold,
                                                   bool wrapped) {
  std::vector<ResurfacedArea> out;
  if (frames.empty()) return out;
  out.reserve(frames.size());
  for (const auto& frame : frames) {
    const auto d = displacements(frames.front(), frame, box, wrapped);
    out.push_back(resurfaced_area(radius, frames.front(), d, in_top_layer,
                                  moved_flags(radius, d, threshold), box));
  }
  return out;
}

}  // namespace tidesurf
