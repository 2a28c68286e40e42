#include "components/dem/engine/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tidesurf::dem {

void PairList::index(std::size_t n) {
  const std::size_t np = pairs.size();
  row_start.assign(n + 1, 0);
  col_start.assign(n + 1, 0);
  for (const Pair& q : pairs) {
    ++row_start[static_cast<std::size_t>(q.i) + 1];
    ++col_start[static_cast<std::size_t>(q.j) + 1];
  }
  for (std::size_t k = 0; k < n; ++k) {
    row_start[k + 1] += row_start[k];
    col_start[k + 1] += col_start[k];
  }
  col_pairs.assign(np, 0);
  std::vector<std::size_t> fill(col_start.begin(), col_start.end() - 1);
  for (std::size_t q = 0; q < np; ++q) col_pairs[fill[pairs[q].j]++] = q;  // ascending q
  result.resize(np);
  history.resize(np);
  touching.resize(np, 0);
}

long PairList::find(std::int32_t i, std::int32_t j) const {
  if (i > j) std::swap(i, j);
  if (i < 0 || static_cast<std::size_t>(i) + 1 >= row_start.size()) return -1;
  auto b = pairs.begin() + static_cast<long>(row_start[i]);
  auto e = pairs.begin() + static_cast<long>(row_start[i + 1]);
  auto it = std::lower_bound(b, e, j, [](const Pair& q, std::int32_t v) { return q.j < v; });
  if (it != e && it->j == j) return it - pairs.begin();
  return -1;
}

namespace {
struct Grid {
  int nx = 0, ny = 0, nz = 0;
  double hx = 0, hy = 0, hz = 0, z0 = 0;
  std::vector<std::size_t> start;  // cell -> first entry in `members`
  std::vector<std::int32_t> members;
  std::vector<int> cell_of;        // particle -> cell (-1 for lofted)
};

Grid make_grid(const Particles& p, double Lx, double Ly, double cell) {
  Grid g;
  g.nx = static_cast<int>(std::floor(Lx / cell));
  g.ny = static_cast<int>(std::floor(Ly / cell));
  if (g.nx < 3 || g.ny < 3) {
    std::ostringstream m;
    m << "DEM box " << Lx << " x " << Ly << " m is narrower than 3 neighbour cells of "
      << cell << " m (2 R_max + skin): enlarge Lx/Ly or reduce the skin";
    throw std::invalid_argument(m.str());
  }
  g.hx = Lx / g.nx;
  g.hy = Ly / g.ny;
  const std::size_t n = p.size();
  double zmin = 0, zmax = 0;
  bool any = false;
  for (std::size_t k = 0; k < n; ++k) {
    if (p.lofted[k]) continue;
    if (!any) {
      zmin = zmax = p.z[k];
      any = true;
    }
    zmin = std::min(zmin, p.z[k]);
    zmax = std::max(zmax, p.z[k]);
  }
  g.hz = cell;
  g.z0 = zmin;
  g.nz = static_cast<int>(std::floor((zmax - zmin) / cell)) + 1;
  const std::size_t ncell = static_cast<std::size_t>(g.nx) * g.ny * g.nz;
  g.start.assign(ncell + 1, 0);
  g.cell_of.assign(n, -1);
  for (std::size_t k = 0; k < n; ++k) {
    if (p.lofted[k]) continue;
    int cx = std::min(g.nx - 1, std::max(0, static_cast<int>(p.x[k] / g.hx)));
    int cy = std::min(g.ny - 1, std::max(0, static_cast<int>(p.y[k] / g.hy)));
    int cz = std::min(g.nz - 1, std::max(0, static_cast<int>((p.z[k] - g.z0) / g.hz)));
    const int c = (cz * g.ny + cy) * g.nx + cx;
    g.cell_of[k] = c;
    ++g.start[static_cast<std::size_t>(c) + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) g.start[c + 1] += g.start[c];
  g.members.assign(g.start[ncell], 0);
  std::vector<std::size_t> fill(g.start.begin(), g.start.end() - 1);
  for (std::size_t k = 0; k < n; ++k)
    if (g.cell_of[k] >= 0) g.members[fill[g.cell_of[k]]++] = static_cast<std::int32_t>(k);
  return g;
}

/// Visits the candidate partners j > i of particle i (with their periodic shifts).
template <class F>
void for_candidates(const Grid& g, const Particles& p, std::size_t i, double Lx, double Ly,
                    double skin, F&& visit) {
  const int c = g.cell_of[i];
  const int cx = c % g.nx, cy = (c / g.nx) % g.ny, cz = c / (g.nx * g.ny);
  const double xi = p.x[i], yi = p.y[i], zi = p.z[i], ri = p.radius[i];
  for (int dz = -1; dz <= 1; ++dz) {
    const int kz = cz + dz;
    if (kz < 0 || kz >= g.nz) continue;
    for (int dy = -1; dy <= 1; ++dy) {
      int ky = cy + dy;
      double sy = 0;
      if (ky < 0) { ky += g.ny; sy = -Ly; }
      if (ky >= g.ny) { ky -= g.ny; sy = Ly; }
      for (int dx = -1; dx <= 1; ++dx) {
        int kx = cx + dx;
        double sx = 0;
        if (kx < 0) { kx += g.nx; sx = -Lx; }
        if (kx >= g.nx) { kx -= g.nx; sx = Lx; }
        const std::size_t cell = static_cast<std::size_t>((kz * g.ny + ky) * g.nx + kx);
        for (std::size_t m = g.start[cell]; m < g.start[cell + 1]; ++m) {
          const std::int32_t j = g.members[m];
          if (static_cast<std::size_t>(j) <= i) continue;
          if (p.frozen[i] && p.frozen[j]) continue;  // two fixed obstacles exert nothing that matters
          const double ddx = p.x[j] + sx - xi, ddy = p.y[j] + sy - yi, ddz = p.z[j] - zi;
          const double cut = ri + p.radius[j] + skin;
          if (ddx * ddx + ddy * ddy + ddz * ddz < cut * cut) visit(j, sx, sy);
        }
      }
    }
  }
}
}  // namespace

double narrowest_periodic_box(double r_max, double skin) { return 3.0 * (2.0 * r_max + skin); }

PairList::Pair make_pair(const Particles& p, std::int32_t i, std::int32_t j, double sx,
                         double sy, double mu_ref) {
  const double mi = p.mass[i], mj = p.mass[j], ri = p.radius[i], rj = p.radius[j];
  const PairScale sc = pair_scale(mi * mj / (mi + mj), mu_ref);
  return PairList::Pair{i, j, sx, sy, sc.stiffness, sc.damping, ri * rj / (ri + rj)};
}

void build_pair_list(const Particles& p, double Lx, double Ly, double skin, double mu_ref,
                     int threads, const PairList& old, PairList& out) {
  const std::size_t n = p.size();
  double rmax = 0;
  for (std::size_t k = 0; k < n; ++k) rmax = std::max(rmax, p.radius[k]);
  const Grid g = make_grid(p, Lx, Ly, 2.0 * rmax + skin);
  // Two passes (count, then fill at fixed offsets) keep the list order independent of the
  // number of threads.
  std::vector<std::size_t> count(n + 1, 0);
  const long ln = static_cast<long>(n);
#pragma omp parallel for schedule(dynamic, 64) num_threads(threads)
  for (long ii = 0; ii < ln; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    if (g.cell_of[i] < 0) continue;
    std::size_t c = 0;
    for_candidates(g, p, i, Lx, Ly, skin, [&](std::int32_t, double, double) { ++c; });
    count[i + 1] = c;
  }
  for (std::size_t k = 0; k < n; ++k) count[k + 1] += count[k];
  out.pairs.assign(count[n], PairList::Pair{0, 0, 0.0, 0.0, 0.0, 0.0, 0.0});
#pragma omp parallel for schedule(dynamic, 64) num_threads(threads)
  for (long ii = 0; ii < ln; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    if (g.cell_of[i] < 0) continue;
    std::size_t w = count[i];
    for_candidates(g, p, i, Lx, Ly, skin, [&](std::int32_t j, double sx, double sy) {
      out.pairs[w++] = make_pair(p, static_cast<std::int32_t>(i), j, sx, sy, mu_ref);
    });
    std::sort(out.pairs.begin() + static_cast<long>(count[i]),
              out.pairs.begin() + static_cast<long>(count[i + 1]),
              [](const PairList::Pair& a, const PairList::Pair& b) { return a.j < b.j; });
  }
  out.history.assign(out.pairs.size(), ContactHistory{{0, 0, 0}, {0, 0, 0}, 0});
  out.touching.assign(out.pairs.size(), 0);
  out.index(n);
  // Carry histories over, keyed by the particle ids: both lists are sorted by (i, j).
  if (old.row_start.size() == n + 1) {
#pragma omp parallel for schedule(dynamic, 64) num_threads(threads)
    for (long ii = 0; ii < ln; ++ii) {
      const std::size_t i = static_cast<std::size_t>(ii);
      std::size_t a = old.row_start[i], ae = old.row_start[i + 1];
      for (std::size_t b = out.row_start[i]; b < out.row_start[i + 1] && a < ae; ++b) {
        while (a < ae && old.pairs[a].j < out.pairs[b].j) ++a;
        if (a < ae && old.pairs[a].j == out.pairs[b].j) {
          out.history[b] = old.history[a];
          out.touching[b] = old.touching[a];
        }
      }
    }
  }
}

std::size_t Contacts::touching_count() const {
  std::size_t c = 0;
  for (auto t : pairs.touching) c += t;
  return c;
}

std::size_t Contacts::floor_count() const {
  std::size_t c = 0;
  for (auto t : floor_touch) c += t;
  return c;
}

const ContactHistory* Contacts::history(std::size_t i, std::size_t j) const {
  const long q = pairs.find(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j));
  if (q < 0 || !pairs.touching[static_cast<std::size_t>(q)]) return nullptr;
  return &pairs.history[static_cast<std::size_t>(q)];
}

}  // namespace tidesurf::dem
