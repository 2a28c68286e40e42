#include "components/dem/engine/self_gravity.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <omp.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "framework/math.hpp"

namespace tidesurf::dem {

SelfGravityMode parse_self_gravity_mode(const std::string& name) {
  if (name == "none") return SelfGravityMode::none;
  if (name == "slab") return SelfGravityMode::slab;
  if (name == "direct") return SelfGravityMode::direct;
  if (name == "radial") return SelfGravityMode::radial;
  throw std::invalid_argument("self-gravity mode '" + name +
                              "' is not known: valid choices are none, slab, direct, radial");
}

const char* to_string(SelfGravityMode mode) {
  switch (mode) {
    case SelfGravityMode::none: return "none";
    case SelfGravityMode::slab: return "slab";
    case SelfGravityMode::direct: return "direct";
    case SelfGravityMode::radial: return "radial";
  }
  return "?";
}

namespace {

[[noreturn]] void bad(const std::string& what) {
  throw std::invalid_argument("self_gravity_acceleration: " + what);
}

/// The particles that take part (not lofted), compacted in index order. x and y are used as
/// stored (possibly a little outside [0, L)): the minimum image below rounds any offset.
struct Active {
  std::vector<std::size_t> index;  // into Particles
  std::vector<double> x, y, z, m, soft;  // soft = softening_fraction * R
  double mass = 0;
};

Active collect(const Particles& p, double softening_fraction) {
  const std::size_t n = p.size();
  if (p.y.size() != n || p.z.size() != n || p.mass.size() != n || p.radius.size() != n ||
      p.lofted.size() != n)
    bad("particle arrays have different sizes (x has " + std::to_string(n) + ")");
  Active a;
  for (auto* v : {&a.x, &a.y, &a.z, &a.m, &a.soft}) v->reserve(n);
  a.index.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (p.lofted[k]) continue;
    if (!std::isfinite(p.x[k]) || !std::isfinite(p.y[k]) || !std::isfinite(p.z[k]) ||
        !(p.mass[k] > 0) || !std::isfinite(p.mass[k]) || !(p.radius[k] > 0) ||
        !std::isfinite(p.radius[k]))
      bad("particle " + std::to_string(k) +
          " has a non-finite position or a non-positive mass or radius");
    a.index.push_back(k);
    a.x.push_back(p.x[k]);
    a.y.push_back(p.y[k]);
    a.z.push_back(p.z[k]);
    a.m.push_back(p.mass[k]);
    a.soft.push_back(softening_fraction * p.radius[k]);
  }
  // Fixed order: the same sum for any thread count.
  for (double m : a.m) a.mass += m;
  return a;
}

// ---- slab -------------------------------------------------------------------------------

void slab(const Active& a, double Lx, double Ly, double G, std::vector<double>& az) {
  const std::size_t na = a.index.size();
  // (height, index) pairs sorted lexicographically: a total order, so the walk below is a
  // pure function of the state; contiguous keys sort about twice as fast as indirect ones.
  std::vector<std::pair<double, std::size_t>> order(na);
  for (std::size_t k = 0; k < na; ++k) order[k] = {a.z[k], k};
  std::sort(order.begin(), order.end());
  // g = 2 pi G (sigma_total - sigma_below + sigma_above) = 2 pi G (2 sigma_above + sigma_same)
  // (see the header); sigma_same holds the particle itself and any others at its height.
  const double scale = 2.0 * constants::pi * G / (Lx * Ly);
  double above = 0;  // kg, mass strictly higher than the current group
  for (std::size_t end = na; end > 0;) {
    std::size_t begin = end - 1;
    while (begin > 0 && order[begin - 1].first == order[end - 1].first) --begin;
    double same = 0;  // [begin, end): the particles at one height
    for (std::size_t k = begin; k < end; ++k) same += a.m[order[k].second];
    const double g = scale * (2.0 * above + same);
    for (std::size_t k = begin; k < end; ++k) az[a.index[order[k].second]] = g;
    above += same;
    end = begin;
  }
}

// ---- direct -----------------------------------------------------------------------------

/// Sum over j in [j0, j1) of m_j d / max(|d|, s_ij)^3, d = minimum image of (r_j - r_i).
/// A tight loop over plain arrays without data-dependent branches (about half the pairs need
/// a periodic shift, in no predictable order). With SSE2 (every x86-64) two lanes take
/// alternate j from j0 and are added at the end: twice as fast as the scalar loop, which GCC
/// does not vectorise (sqrt's errno check, and it may not reorder the sums). Each pair term is
/// the same IEEE operations in both paths; only the fixed summation order differs, so the
/// result is a pure function of the input (any thread count, any alignment).
inline void pair_sum(const double* __restrict x, const double* __restrict y,
                     const double* __restrict z, const double* __restrict m,
                     const double* __restrict soft, std::size_t j0, std::size_t j1, double xi,
                     double yi, double zi, double si, double Lx, double Ly, double& sx,
                     double& sy, double& sz) {
  // (t + 1.5 2^52) - 1.5 2^52 rounds t to the nearest integer (ties to even) for |t| < 2^51
  // in the default rounding mode; it is odd in t, so d_ji = -d_ij exactly and pair (i, j)
  // and (j, i) use the same image (Newton's third law to rounding).
  constexpr double round_magic = 6755399441055744.0;
  const double ilx = 1.0 / Lx, ily = 1.0 / Ly;
  double ax = 0, ay = 0, az = 0;
  std::size_t j = j0;
#if defined(__SSE2__)
  {
    const __m128d vxi = _mm_set1_pd(xi), vyi = _mm_set1_pd(yi), vzi = _mm_set1_pd(zi);
    const __m128d vsi = _mm_set1_pd(si), vM = _mm_set1_pd(round_magic);
    const __m128d vLx = _mm_set1_pd(Lx), vLy = _mm_set1_pd(Ly);
    const __m128d vix = _mm_set1_pd(ilx), viy = _mm_set1_pd(ily);
    __m128d sx2 = _mm_setzero_pd(), sy2 = _mm_setzero_pd(), sz2 = _mm_setzero_pd();
    for (; j + 2 <= j1; j += 2) {
      __m128d dx = _mm_sub_pd(_mm_loadu_pd(x + j), vxi);
      __m128d dy = _mm_sub_pd(_mm_loadu_pd(y + j), vyi);
      const __m128d dz = _mm_sub_pd(_mm_loadu_pd(z + j), vzi);
      const __m128d nx = _mm_sub_pd(_mm_add_pd(_mm_mul_pd(dx, vix), vM), vM);
      const __m128d ny = _mm_sub_pd(_mm_add_pd(_mm_mul_pd(dy, viy), vM), vM);
      dx = _mm_sub_pd(dx, _mm_mul_pd(vLx, nx));
      dy = _mm_sub_pd(dy, _mm_mul_pd(vLy, ny));
      const __m128d s = _mm_add_pd(vsi, _mm_loadu_pd(soft + j));
      __m128d r2 = _mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy));
      r2 = _mm_add_pd(r2, _mm_mul_pd(dz, dz));
      r2 = _mm_max_pd(r2, _mm_mul_pd(s, s));
      const __m128d w = _mm_div_pd(_mm_loadu_pd(m + j), _mm_mul_pd(r2, _mm_sqrt_pd(r2)));
      sx2 = _mm_add_pd(sx2, _mm_mul_pd(w, dx));
      sy2 = _mm_add_pd(sy2, _mm_mul_pd(w, dy));
      sz2 = _mm_add_pd(sz2, _mm_mul_pd(w, dz));
    }
    double t[2];
    _mm_storeu_pd(t, sx2); ax = t[0] + t[1];
    _mm_storeu_pd(t, sy2); ay = t[0] + t[1];
    _mm_storeu_pd(t, sz2); az = t[0] + t[1];
  }
#endif
  for (; j < j1; ++j) {
    double dx = x[j] - xi;
    double dy = y[j] - yi;
    const double dz = z[j] - zi;
    dx -= Lx * ((dx * ilx + round_magic) - round_magic);
    dy -= Ly * ((dy * ily + round_magic) - round_magic);
    const double s = si + soft[j];
    double r2 = dx * dx + dy * dy + dz * dz;
    r2 = r2 < s * s ? s * s : r2;
    const double w = m[j] / (r2 * std::sqrt(r2));
    ax += w * dx;
    ay += w * dy;
    az += w * dz;
  }
  sx += ax;
  sy += ay;
  sz += az;
}

// Far field. The minimum-image sum sees, around particle i, only the square
// |x - x_i| <= a, |y - y_i| <= b (a = Lx/2, b = Ly/2). Outside it, the periodic layer is
// treated as uniform sheets: particle j's images form a sheet of density m_j/(Lx Ly) at
// height z_j, and the sheet minus the square pulls i towards it with
//     G sigma_j (2 pi - Omega(h)),  Omega = 4 atan(a b / (|h| sqrt(h^2 + a^2 + b^2))),
// h = z_j - z_i (Omega = solid angle of the square seen from i). With c^2 = a^2 + b^2,
//     2 pi - Omega = 4 [ |h| c/(a b) + |h|^3 (1/(2 a b c) - c^3/(3 a^3 b^3)) ] + O(h^5),
// odd in h once signed, so the sum over j needs only the moments sum m_j h^k (k = 1, 3), O(N).
// The linear term is what plain truncation loses: for a square box of side L it is
//     0.900 (z_mean - z_i)/L  times the slab scale 4 pi G sigma_total,
// i.e. +-3.4 % at the floor/top of the seed bed (0.6 m deep, L = 8 m) and +-1.1 % for a
// 0.5 m layer in a 20 m box. The series' own error, relative to 2 pi G sigma_j per sheet, is
// 1.8e-8 at |h| = 0.15 m, 1.8e-5 at 0.6 m, 2.3e-4 at 1 m and 6.4e-3 at L/4 = 2 m for L = 8 m
// (beds deeper than about L/4 need a wider box anyway). Being odd in h, the term conserves
// momentum like the pair sum.
void far_field(const Active& a, double Lx, double Ly, double G, std::vector<double>& az_active) {
  const std::size_t na = a.index.size();
  if (na == 0) return;
  const double ha = 0.5 * Lx, hb = 0.5 * Ly;
  const double c = std::sqrt(ha * ha + hb * hb);
  const double k1 = 4.0 * c / (ha * hb);
  const double k3 =
      4.0 * (1.0 / (2.0 * ha * hb * c) - c * c * c / (3.0 * ha * ha * ha * hb * hb * hb));
  // Moments about the mean height (smaller cancellation than about z = 0).
  double zm = 0;
  for (std::size_t k = 0; k < na; ++k) zm += a.m[k] * a.z[k];
  zm /= a.mass;
  double c1 = 0, c2 = 0, c3 = 0;
  for (std::size_t k = 0; k < na; ++k) {
    const double u = a.z[k] - zm;
    c1 += a.m[k] * u;
    c2 += a.m[k] * u * u;
    c3 += a.m[k] * u * u * u;
  }
  const double scale = G / (Lx * Ly);
  for (std::size_t k = 0; k < na; ++k) {
    const double u = a.z[k] - zm;  // sum_j m_j h_j^n = sum_j m_j (u_j - u)^n, j = k adds 0
    const double p1 = c1 - u * a.mass;
    const double p3 = c3 - 3.0 * u * c2 + 3.0 * u * u * c1 - u * u * u * a.mass;
    az_active[k] += scale * (k1 * p1 + k3 * p3);
  }
}

void direct(const Active& a, double Lx, double Ly, const SelfGravityOptions& o, int threads,
            std::vector<double>& ax, std::vector<double>& ay, std::vector<double>& az) {
  const std::size_t na = a.index.size();
  std::vector<double> bx(na), by(na), bz(na);
  const double* x = a.x.data();
  const double* y = a.y.data();
  const double* z = a.z.data();
  const double* m = a.m.data();
  const double* s = a.soft.data();
  const long nl = static_cast<long>(na);
  const int nt = threads > 0 ? threads : omp_get_max_threads();
  // Each i is summed by one thread, j in index order: bitwise the same for any thread count.
#pragma omp parallel for schedule(static, 16) num_threads(nt)
  for (long il = 0; il < nl; ++il) {
    const std::size_t i = static_cast<std::size_t>(il);
    double sx = 0, sy = 0, sz = 0;
    pair_sum(x, y, z, m, s, 0, i, x[i], y[i], z[i], s[i], Lx, Ly, sx, sy, sz);
    pair_sum(x, y, z, m, s, i + 1, na, x[i], y[i], z[i], s[i], Lx, Ly, sx, sy, sz);
    bx[i] = o.G * sx;
    by[i] = o.G * sy;
    bz[i] = o.G * sz;
  }
  if (o.far_field) far_field(a, Lx, Ly, o.G, bz);
  // The tape holds -2 pi G sigma_total z_hat, the layer's mean field at its top surface.
  const double tape =
      o.subtract_tape_field ? 2.0 * constants::pi * o.G * a.mass / (Lx * Ly) : 0.0;
  for (std::size_t k = 0; k < na; ++k) {
    ax[a.index[k]] = bx[k];
    ay[a.index[k]] = by[k];
    az[a.index[k]] = bz[k] + tape;
  }
}

// ---- radial (a free rubble pile) ----------------------------------------------------------

void radial(const Active& a, double G, std::vector<double>& ax, std::vector<double>& ay,
            std::vector<double>& az) {
  const std::size_t na = a.index.size();
  double cx = 0, cy = 0, cz = 0;
  for (std::size_t k = 0; k < na; ++k) {
    cx += a.m[k] * a.x[k];
    cy += a.m[k] * a.y[k];
    cz += a.m[k] * a.z[k];
  }
  cx /= a.mass; cy /= a.mass; cz /= a.mass;
  std::vector<std::pair<double, std::size_t>> order(na);  // (r^2, k): a total order
  for (std::size_t k = 0; k < na; ++k) {
    const double dx = a.x[k] - cx, dy = a.y[k] - cy, dz = a.z[k] - cz;
    order[k] = {dx * dx + dy * dy + dz * dz, k};
  }
  std::sort(order.begin(), order.end());
  double inside = 0;  // mass closer to the centre than the grain (itself excluded)
  for (const auto& [r2, k] : order) {
    // Softened at the grain's own radius: the few grains at the very centre stay finite.
    const double r = std::max(std::sqrt(r2), a.soft[k]);
    const double s = r2 > 0 ? -G * inside / (r * r * std::sqrt(r2)) : 0.0;
    ax[a.index[k]] = s * (a.x[k] - cx);
    ay[a.index[k]] = s * (a.y[k] - cy);
    az[a.index[k]] = s * (a.z[k] - cz);
    inside += a.m[k];
  }
  // An outer grain pulls on the inner mass, which does not pull back here: the shell field's
  // net force on a lumpy pile is not zero and would drive the whole pile off. Newton's field
  // has none, so remove it (the centre of mass stays at rest).
  double fx = 0, fy = 0, fz = 0;
  for (std::size_t k = 0; k < na; ++k) {
    fx += a.m[k] * ax[a.index[k]];
    fy += a.m[k] * ay[a.index[k]];
    fz += a.m[k] * az[a.index[k]];
  }
  for (std::size_t k = 0; k < na; ++k) {
    ax[a.index[k]] -= fx / a.mass;
    ay[a.index[k]] -= fy / a.mass;
    az[a.index[k]] -= fz / a.mass;
  }
}

}  // namespace

void self_gravity_acceleration(const Particles& p, double Lx, double Ly,
                               const SelfGravityOptions& o, std::vector<double>& ax,
                               std::vector<double>& ay, std::vector<double>& az, int threads) {
  if (!(Lx > 0) || !std::isfinite(Lx) || !(Ly > 0) || !std::isfinite(Ly)) {
    std::ostringstream m;
    m << "box Lx = " << Lx << ", Ly = " << Ly << " m is invalid: both must be finite and > 0";
    bad(m.str());
  }
  if (!(o.G > 0) || !std::isfinite(o.G)) {
    std::ostringstream m;
    m << "G = " << o.G << " is invalid: must be finite and > 0 (m^3 kg^-1 s^-2)";
    bad(m.str());
  }
  if (!(o.softening_fraction > 0) || !std::isfinite(o.softening_fraction)) {
    std::ostringstream m;
    m << "softening_fraction = " << o.softening_fraction
      << " is invalid: must be finite and > 0 (1 = the sum of the radii)";
    bad(m.str());
  }
  const std::size_t n = p.size();
  ax.assign(n, 0.0);
  ay.assign(n, 0.0);
  az.assign(n, 0.0);
  if (o.mode == SelfGravityMode::none) return;
  const Active a = collect(p, o.softening_fraction);
  if (o.mode == SelfGravityMode::slab)
    slab(a, Lx, Ly, o.G, az);
  else if (o.mode == SelfGravityMode::radial)
    radial(a, o.G, ax, ay, az);
  else
    direct(a, Lx, Ly, o, threads, ax, ay, az);
}

}  // namespace tidesurf::dem
