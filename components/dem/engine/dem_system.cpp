#include "components/dem/engine/dem_system.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tidesurf::dem {

namespace {
// Particle loops run over fixed blocks so that per-block partial sums (and hence every
// reduction) are independent of the thread count.
constexpr long kBlock = 256;
long block_count(std::size_t n) { return (static_cast<long>(n) + kBlock - 1) / kBlock; }

KernelConstants kernel_constants(const DemParams& p, const ContactConstants& c, double dt) {
  return KernelConstants{c.k_n, c.k_t, c.alpha_n, c.alpha_t, p.mu_s, p.mu_r, p.mu_t, p.beta, dt};
}

// Pass 2 of compute_forces works through the overlapping pairs kChunk at a time, with the
// chunk's inputs and outputs in these arrays (45 KB at 128; 256, at 90 KB, measured 1.5x
// slower, 64 about 3 % slower).
constexpr int kChunk = 128;
struct ContactChunk {
  // inputs: separation (j - i), R_i + R_j, min(R_i, R_j), R_i, R_j, v_i - v_j,
  // R_i w_i + R_j w_j, w_i - w_j, the pair's stiffness and dashpot factors, R_r, touching
  // before, history
  alignas(64) double dx[kChunk], dy[kChunk], dz[kChunk], sumR[kChunk], rmin[kChunk];
  alignas(64) double ovr[kChunk];  // overlap / rmin, for the overlap stop
  alignas(64) double Ri[kChunk], Rj[kChunk], dvx[kChunk], dvy[kChunk], dvz[kChunk];
  alignas(64) double swx[kChunk], swy[kChunk], swz[kChunk], wrx[kChunk], wry[kChunk], wrz[kChunk];
  alignas(64) double ks[kChunk], damp[kChunk], rr[kChunk];
  alignas(64) double s0[kChunk], s1[kChunk], s2[kChunk], r0[kChunk], r1[kChunk], r2[kChunk];
  alignas(64) double hq[kChunk];
  alignas(64) std::int64_t was[kChunk], rare[kChunk];  // 64-bit, as the doubles: one vector width
  // outputs: force on i, torques on i and j, the new history
  alignas(64) double fx[kChunk], fy[kChunk], fz[kChunk];
  alignas(64) double tix[kChunk], tiy[kChunk], tiz[kChunk], tjx[kChunk], tjy[kChunk], tjz[kChunk];
  alignas(64) double os0[kChunk], os1[kChunk], os2[kChunk], or0[kChunk], or1[kChunk], or2[kChunk];
  alignas(64) double oq[kChunk];

  ContactHistory history_in(int u) const {
    return ContactHistory{{s0[u], s1[u], s2[u]}, {r0[u], r1[u], r2[u]}, hq[u]};
  }
  /// Stores contact u's results: F on i, the torques M + (R_i n) x F on i and
  /// -M + (-R_j n) x (-F) on j, and the new history.
  void set_outputs(int u, const double* n, const ContactHistory& h, const double* F,
                   const double* M) {
    const double nf[3] = {n[1] * F[2] - n[2] * F[1], n[2] * F[0] - n[0] * F[2],
                          n[0] * F[1] - n[1] * F[0]};
    fx[u] = F[0]; fy[u] = F[1]; fz[u] = F[2];
    tix[u] = M[0] + Ri[u] * nf[0]; tiy[u] = M[1] + Ri[u] * nf[1]; tiz[u] = M[2] + Ri[u] * nf[2];
    tjx[u] = -M[0] + Rj[u] * nf[0]; tjy[u] = -M[1] + Rj[u] * nf[1]; tjz[u] = -M[2] + Rj[u] * nf[2];
    os0[u] = h.s[0]; os1[u] = h.s[1]; os2[u] = h.s[2];
    or0[u] = h.r[0]; or1[u] = h.r[1]; or2[u] = h.r[2];
    oq[u] = h.q;
  }
};

/// Contact u's unit normal n (i towards j), overlap, and relative velocities: of i's contact
/// point w.r.t. j's, v_i - v_j + (R_i w_i + R_j w_j) x n, and w_i - w_j.
inline void chunk_contact_geometry(const ContactChunk& ch, int u, double* n, double& ov,
                                   double* vrel, double* wrel) {
  const double dist = std::sqrt(ch.dx[u] * ch.dx[u] + ch.dy[u] * ch.dy[u] + ch.dz[u] * ch.dz[u]);
  const double inv = 1.0 / dist;
  n[0] = ch.dx[u] * inv;
  n[1] = ch.dy[u] * inv;
  n[2] = ch.dz[u] * inv;
  ov = ch.sumR[u] - dist;
  vrel[0] = ch.dvx[u] + ch.swy[u] * n[2] - ch.swz[u] * n[1];
  vrel[1] = ch.dvy[u] + ch.swz[u] * n[0] - ch.swx[u] * n[2];
  vrel[2] = ch.dvz[u] + ch.swx[u] * n[1] - ch.swy[u] * n[0];
  wrel[0] = ch.wrx[u];
  wrel[1] = ch.wry[u];
  wrel[2] = ch.wrz[u];
}

/// Pass (b) of compute_forces: the contact law's common case for the chunk's first cn
/// contacts, as one vectorised loop; contacts that need a rare branch are flagged in ch.rare.
/// Returns the largest overlap relative to the smaller radius. (`GCC ivdep`, not `omp simd`:
/// with `omp simd` GCC 12 gives every local array one copy per lane in memory, the stores to
/// them become scatters and the loop stays scalar. Checked with -fopt-info-vec.)
#if defined(__GNUC__)
__attribute__((noinline))
#endif
double contact_law_common(const KernelConstants& kc, bool edges, int cn, ContactChunk& ch) {
#pragma GCC ivdep
  for (int u = 0; u < cn; ++u) {
    double nrm[3], ov, vrel[3], wrel[3];
    chunk_contact_geometry(ch, u, nrm, ov, vrel, wrel);
    ch.ovr[u] = ov / ch.rmin[u];
    ContactHistory h = ch.history_in(u);
    double F[3], M[3];
    bool rare = false;
    contact_kernel_t<true>(kc, nrm, ov, vrel, wrel, ch.ks[u], ch.damp[u], ch.rr[u], edges,
                           ch.was[u] != 0, h, F, M, rare);
    ch.rare[u] = rare;
    ch.set_outputs(u, nrm, h, F, M);
  }
  double maxov = 0;
  for (int u = 0; u < cn; ++u) maxov = std::max(maxov, ch.ovr[u]);
  return maxov;
}

inline void cross_add(const double* a, const double* b, double s, double* out) {
  out[0] += s * (a[1] * b[2] - a[2] * b[1]);
  out[1] += s * (a[2] * b[0] - a[0] * b[2]);
  out[2] += s * (a[0] * b[1] - a[1] * b[0]);
}
}  // namespace

DemSystem::DemSystem(const DemParams& params, const std::vector<double>& radii,
                     const std::vector<Vec3>& positions, double grain_density, double t0)
    : params_(params), t_(t0) {
  validate(params_);
  if (radii.size() != positions.size())
    throw std::invalid_argument("DemSystem: " + std::to_string(radii.size()) + " radii but " +
                                std::to_string(positions.size()) + " positions");
  if (radii.empty()) throw std::invalid_argument("DemSystem: no particles");
  if (!(grain_density > 0))
    throw std::invalid_argument("DemSystem: grain density " + std::to_string(grain_density) +
                                " kg/m^3 must be > 0");
  const std::size_t n = radii.size();
  p_.resize(n);
  double rmin = radii[0], rmax = radii[0];
  for (std::size_t k = 0; k < n; ++k) {
    const double r = radii[k];
    if (!(r > 0) || !std::isfinite(r))
      throw std::invalid_argument("DemSystem: particle " + std::to_string(k) + " has radius " +
                                  std::to_string(r) + " m; radii must be > 0");
    if (!positions[k].allFinite())
      throw std::invalid_argument("DemSystem: particle " + std::to_string(k) +
                                  " has a non-finite position");
    if (params_.floor && positions[k].z() < 0)
      throw std::invalid_argument("DemSystem: particle " + std::to_string(k) + " at z = " +
                                  std::to_string(positions[k].z()) +
                                  " m is below the floor z = 0");
    rmin = std::min(rmin, r);
    rmax = std::max(rmax, r);
    p_.radius[k] = r;
    p_.mass[k] = grain_density * 4.0 / 3.0 * constants::pi * r * r * r;
    p_.inertia[k] = 0.4 * p_.mass[k] * r * r;
    // Wrap into the box now; image counters keep the unwrapped position continuous.
    const double fx = std::floor(positions[k].x() / params_.Lx);
    const double fy = std::floor(positions[k].y() / params_.Ly);
    p_.x[k] = positions[k].x() - fx * params_.Lx;
    p_.y[k] = positions[k].y() - fy * params_.Ly;
    p_.z[k] = positions[k].z();
    p_.ix[k] = static_cast<std::int64_t>(fx);
    p_.iy[k] = static_cast<std::int64_t>(fy);
  }
  const double mmin = grain_density * 4.0 / 3.0 * constants::pi * rmin * rmin * rmin;
  const double mmax = grain_density * 4.0 / 3.0 * constants::pi * rmax * rmax * rmax;
  c_ = derive_constants(params_, rmin, rmax, mmin, mmax);
  contacts_.floor_history.assign(n, ContactHistory{{0, 0, 0}, {0, 0, 0}, 0});
  contacts_.floor_touch.assign(n, 0);
  active_.asleep.assign(n, 0);
  active_.rest_checks.assign(n, 0);
  accel_ = [](double) { return Vec3::Zero(); };
  rebuild();
  mark_reference();
  initialize_forces();
}

int DemSystem::default_max_threads() { return omp_get_max_threads(); }

int DemSystem::threads() const {
  if (threads_ > 0) return threads_;
  // Small systems: thread start-up and barriers cost more than the work (and spin badly on a
  // loaded machine). Results are the same either way.
  return size() < 2048 ? 1 : tuner_.threads();
}

void DemSystem::initialize_forces() {
  const std::size_t n = size();
  for (auto* v : {&pvx_, &pvy_, &pvz_, &pwx_, &pwy_, &pwz_}) v->resize(n);
  pvx_ = p_.vx; pvy_ = p_.vy; pvz_ = p_.vz;
  pwx_ = p_.wx; pwy_ = p_.wy; pwz_ = p_.wz;
  g_last_ = accel_(t_);
  // Springs are not advanced by this evaluation (spring_dt = 0): it only fills the forces
  // needed by the first half kick.
  compute_forces(0.0);
  restart_energy_account();
}

void DemSystem::restart_energy_account() {
  energy_.restart(kinetic_energy() + elastic_energy());
}

void DemSystem::set_acceleration(AccelerationFn g) {
  if (!g) throw std::invalid_argument("DemSystem::set_acceleration: empty function");
  accel_ = std::move(g);
  // Only the field value at the current time changes; contact forces are kept as they are
  // (recomputing them would perturb the springs and break bitwise resume after load()).
  g_last_ = accel_(t_);
}

void DemSystem::set_stiffness(double k_n, double dt) {
  if (!(k_n > 0) || !(dt > 0))
    throw std::invalid_argument("DemSystem::set_stiffness: k_n = " + std::to_string(k_n) +
                                " N/m and dt = " + std::to_string(dt) + " s must be > 0");
  c_.k_n = k_n;
  c_.dt = dt;
  complete_constants(c_, params_);
  c_.rule = "k_n = " + std::to_string(k_n) + " N/m, dt = " + std::to_string(dt) +
            " s (set_stiffness)";
  compute_forces(0.0);
  restart_energy_account();
}

void DemSystem::set_contact(const ContactConstants& c) {
  if (!(c.k_n > 0) || !(c.dt > 0) || !(c.mu_ref >= 0))
    throw std::invalid_argument("DemSystem::set_contact: k_n = " + std::to_string(c.k_n) +
                                " N/m, dt = " + std::to_string(c.dt) + " s and mu_ref = " +
                                std::to_string(c.mu_ref) + " kg must be > 0, > 0 and >= 0");
  const ContactConstants old = c_;
  c_ = c;
  params_.contact_law = c.mu_ref > 0 ? ContactLaw::seed_table : ContactLaw::constant_stiffness;
  // The grain sizes are this system's, whatever the caller derived them from.
  c_.m_min = old.m_min; c_.m_max = old.m_max; c_.r_min = old.r_min; c_.r_max = old.r_max;
  for (auto& pr : contacts_.pairs.pairs) pr = make_pair(p_, pr.i, pr.j, pr.sx, pr.sy, c_.mu_ref);
  compute_forces(0.0);
  restart_energy_account();
}

void DemSystem::reset_clock(double t0) {
  t_ = t0;
  g_last_ = accel_(t_);
}

void DemSystem::set_velocity(std::size_t i, const Vec3& v) {
  p_.vx[i] = v.x(); p_.vy[i] = v.y(); p_.vz[i] = v.z();
  pvx_[i] = v.x(); pvy_[i] = v.y(); pvz_[i] = v.z();
  active_.mark_awake(i);  // a grain set moving is awake
  restart_energy_account();
}

void DemSystem::set_spin(std::size_t i, const Vec3& w) {
  p_.wx[i] = w.x(); p_.wy[i] = w.y(); p_.wz[i] = w.z();
  pwx_[i] = w.x(); pwy_[i] = w.y(); pwz_[i] = w.z();
  active_.mark_awake(i);
  restart_energy_account();
}

Vec3 DemSystem::unwrapped_position(std::size_t i) const {
  return {p_.x[i] + static_cast<double>(p_.ix[i]) * params_.Lx,
          p_.y[i] + static_cast<double>(p_.iy[i]) * params_.Ly, p_.z[i]};
}

Vec3 DemSystem::displacement(std::size_t i) const {
  return unwrapped_position(i) - Vec3(ux0_[i], uy0_[i], uz0_[i]);
}

void DemSystem::mark_reference() {
  const std::size_t n = size();
  ux0_.resize(n); uy0_.resize(n); uz0_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 u = unwrapped_position(k);
    ux0_[k] = u.x(); uy0_[k] = u.y(); uz0_[k] = u.z();
  }
}

void DemSystem::rebuild() {
  const std::size_t n = size();
  const double Lx = params_.Lx, Ly = params_.Ly;
  for (std::size_t k = 0; k < n; ++k) {
    if (p_.x[k] < 0) { p_.x[k] += Lx; --p_.ix[k]; }
    else if (p_.x[k] >= Lx) { p_.x[k] -= Lx; ++p_.ix[k]; }
    if (p_.y[k] < 0) { p_.y[k] += Ly; --p_.iy[k]; }
    else if (p_.y[k] >= Ly) { p_.y[k] -= Ly; ++p_.iy[k]; }
  }
  PairList fresh;
  build_pair_list(p_, Lx, Ly, params_.skin, c_.mu_ref, threads(), contacts_.pairs, fresh);
  contacts_.pairs = std::move(fresh);
  xref_ = p_.x; yref_ = p_.y; zref_ = p_.z;
  ++nrebuild_;
  if (gravity_.on()) gravity_.update(p_, Lx, Ly, threads());  // p_ is at the rebuild positions now
}

namespace {
/// Interleaves the low 16 bits of x and y (Morton order of a 2-D grid).
std::uint32_t morton2(std::uint32_t x, std::uint32_t y) {
  auto spread = [](std::uint32_t v) {
    v &= 0xffff;
    v = (v | (v << 8)) & 0x00ff00ff;
    v = (v | (v << 4)) & 0x0f0f0f0f;
    v = (v | (v << 2)) & 0x33333333;
    v = (v | (v << 1)) & 0x55555555;
    return v;
  };
  return spread(x) | (spread(y) << 1);
}

template <class T>
void permute(std::vector<T>& v, const std::vector<std::size_t>& perm) {
  if (v.size() != perm.size()) return;  // optional arrays (empty when unused)
  std::vector<T> old = v;
  for (std::size_t k = 0; k < perm.size(); ++k) v[k] = old[perm[k]];
}
}  // namespace

std::vector<std::size_t> DemSystem::sort_spatially() {
  const std::size_t n = size();
  double rmax = 0;
  for (std::size_t k = 0; k < n; ++k) rmax = std::max(rmax, p_.radius[k]);
  // Columns one grain diameter wide: a grain's partners are in its own and the 8 adjacent
  // columns, which the Morton curve keeps mostly within a few columns' worth of indices.
  const double cell = 2.0 * rmax;
  const double Lx = params_.Lx, Ly = params_.Ly;
  std::vector<std::uint32_t> column(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double x = p_.x[k] - Lx * std::floor(p_.x[k] / Lx);
    const double y = p_.y[k] - Ly * std::floor(p_.y[k] / Ly);
    column[k] = morton2(static_cast<std::uint32_t>(x / cell), static_cast<std::uint32_t>(y / cell));
  }
  std::vector<std::size_t> perm(n);
  for (std::size_t k = 0; k < n; ++k) perm[k] = k;
  std::stable_sort(perm.begin(), perm.end(), [&](std::size_t a, std::size_t b) {
    if (column[a] != column[b]) return column[a] < column[b];
    return p_.z[a] < p_.z[b];
  });
  reorder(perm);
  return perm;
}

void DemSystem::reorder(const std::vector<std::size_t>& perm) {
  const std::size_t n = size();
  std::vector<std::size_t> inv(n, n);
  if (perm.size() == n)
    for (std::size_t k = 0; k < n; ++k)
      if (perm[k] < n) inv[perm[k]] = k;
  for (std::size_t k = 0; k < n; ++k)
    if (inv[k] == n)
      throw std::invalid_argument("DemSystem::reorder: not a permutation of the " +
                                  std::to_string(n) + " particles");

  // The touching pairs in the new numbering (i < j again: swapping the roles of i and j
  // reverses n and the relative motion, so the tangential and rolling springs change sign;
  // the twisting angle, about n of the relative spin, does not).
  struct Remapped {
    PairList::Pair pair;
    ContactHistory h;
  };
  std::vector<Remapped> kept;
  for (std::size_t q = 0; q < contacts_.pairs.size(); ++q) {
    if (!contacts_.pairs.touching[q]) continue;
    PairList::Pair pr = contacts_.pairs.pairs[q];
    ContactHistory h = contacts_.pairs.history[q];
    pr.i = static_cast<std::int32_t>(inv[static_cast<std::size_t>(pr.i)]);
    pr.j = static_cast<std::int32_t>(inv[static_cast<std::size_t>(pr.j)]);
    if (pr.i > pr.j) {
      std::swap(pr.i, pr.j);
      pr.sx = -pr.sx;
      pr.sy = -pr.sy;
      for (int a = 0; a < 3; ++a) {
        h.s[a] = -h.s[a];
        h.r[a] = -h.r[a];
      }
    }
    kept.push_back({pr, h});
  }
  std::sort(kept.begin(), kept.end(), [](const Remapped& a, const Remapped& b) {
    return a.pair.i != b.pair.i ? a.pair.i < b.pair.i : a.pair.j < b.pair.j;
  });
  PairList remapped;
  for (const Remapped& r : kept) {
    remapped.pairs.push_back(r.pair);
    remapped.history.push_back(r.h);
    remapped.touching.push_back(1);
  }
  remapped.index(n);

  for (auto* v : {&p_.x, &p_.y, &p_.z, &p_.vx, &p_.vy, &p_.vz, &p_.wx, &p_.wy, &p_.wz, &p_.fx,
                  &p_.fy, &p_.fz, &p_.tx, &p_.ty, &p_.tz, &p_.radius, &p_.mass, &p_.inertia,
                  &pvx_, &pvy_, &pvz_, &pwx_, &pwy_, &pwz_, &xref_, &yref_, &zref_, &ux0_,
                  &uy0_, &uz0_, &gravity_.x, &gravity_.y, &gravity_.z})
    permute(*v, perm);
  permute(p_.ix, perm);
  permute(p_.iy, perm);
  permute(p_.lofted, perm);
  permute(p_.frozen, perm);
  permute(active_.asleep, perm);
  permute(active_.rest_checks, perm);
  permute(contacts_.floor_history, perm);
  permute(contacts_.floor_touch, perm);
  contacts_.pairs = std::move(remapped);
  rebuild();  // the full neighbour list, carrying the remapped histories over
}

void DemSystem::compute_forces(double spring_dt, const Vec3* kick_g) {
  const KernelConstants kc = kernel_constants(params_, c_, spring_dt);
  const long np = static_cast<long>(contacts_.pairs.size());
  const long nb = block_count(size());
  const long n = static_cast<long>(size());
  const double* x = p_.x.data(); const double* y = p_.y.data(); const double* z = p_.z.data();
  const double* R = p_.radius.data(); const double* m = p_.mass.data();
  const double* vx = pvx_.data(); const double* vy = pvy_.data(); const double* vz = pvz_.data();
  const double* wx = pwx_.data(); const double* wy = pwy_.data(); const double* wz = pwz_.data();
  const PairList::Pair* pr = contacts_.pairs.pairs.data();
  ContactHistory* hist = contacts_.pairs.history.data();
  std::uint8_t* touch = contacts_.pairs.touching.data();
  PairList::Result* res = contacts_.pairs.result.data();
  const bool has_floor = params_.floor;
  const double mu_ref = c_.mu_ref;
  // The edge correction needs the true step; spring_dt = 0 marks a state-only evaluation.
  const bool edges = spring_dt > 0;
  const bool kick = kick_g != nullptr;
  const double hdt = 0.5 * spring_dt;
  const double kgx = kick ? kick_g->x() : 0.0, kgy = kick ? kick_g->y() : 0.0,
               kgz = kick ? kick_g->z() : 0.0;
  const bool sg = gravity_.on();
  const double* sgx = sg ? gravity_.x.data() : nullptr;
  const double* sgy = sg ? gravity_.y.data() : nullptr;
  const double* sgz = sg ? gravity_.z.data() : nullptr;
  const int nthreads = threads();
  overlapping_.resize(static_cast<std::size_t>(np));
  std::int32_t* active = overlapping_.data();
  std::vector<double> maxov_of(static_cast<std::size_t>(nthreads), 0.0);
  row_sum_.resize(6 * static_cast<std::size_t>(n));
  double* row_sum = row_sum_.data();
  const std::size_t* row_start = contacts_.pairs.row_start.data();
  const std::uint8_t* asleep = active_.asleep.data();
  const bool sleeping = active_.enabled();
#pragma omp parallel num_threads(nthreads)
  {
    // Each thread takes the pairs (rows) of a fixed contiguous share of the particles, so a
    // particle's own rows are summed by one thread, in pair order, whatever the thread count.
    const long tid = omp_get_thread_num(), nth = omp_get_num_threads();
    const long k0 = n * tid / nth, k1 = n * (tid + 1) / nth;
    const long q0 = static_cast<long>(row_start[k0]), q1 = static_cast<long>(row_start[k1]);
    double maxov = 0;
    // Pass 1: which listed pairs overlap now. About 40 % of the listed pairs do not, in a
    // pattern the branch predictor cannot learn on a poured bed; compacting the overlapping
    // ones without a branch keeps the contact kernel below free of that coin toss (measured
    // in docs/performance.md). A pair that stopped touching (rare) loses its history, and its
    // result slot is zeroed so the accumulation can add every listed pair unconditionally.
    long na = q0;
    for (long q = q0; q < q1; ++q) {
      const int i = pr[q].i, j = pr[q].j;
      // Two sleepers: nothing moves between them; the pair, its history and result wait.
      if (sleeping && (asleep[i] & asleep[j])) continue;
      const double dx = x[j] + pr[q].sx - x[i], dy = y[j] + pr[q].sy - y[i], dz = z[j] - z[i];
      const double sumR = R[i] + R[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      const bool overlaps = r2 < sumR * sumR;
      if (!overlaps & (touch[q] != 0)) {
        hist[q] = ContactHistory{{0, 0, 0}, {0, 0, 0}, 0};
        res[q] = PairList::Result{{0, 0, 0}, {0, 0, 0}};
        touch[q] = 0;
      }
      active[na] = static_cast<std::int32_t>(q);
      na += overlaps;
    }
    // Pass 2: the contact law for the overlapping pairs, in chunks of kChunk contacts: (a) the
    // chunk's inputs are gathered from the particles and pairs into small arrays (ContactChunk),
    // (b) the contact law runs over them as one vectorised loop, (c) the results go back to
    // the pairs. In scalar form (one contact after the other) each contact opened with a
    // square root and a division and ran ~300 dependent instructions: the processor could
    // not overlap consecutive contacts. The operations per contact are those of the scalar
    // code, so the bits are too (branches become selects; IEEE sqrt and division are exact
    // in vector form). Particle i's force and torque from its rows are summed in (c), in pair
    // order from zero; j's share goes through the result slot.
    for (long k = k0; k < k1; ++k)
      for (int c = 0; c < 6; ++c) row_sum[6 * k + c] = 0.0;
    long cur = na > q0 ? pr[active[q0]].i : -1;
    double Fi[3] = {0, 0, 0}, Ti[3] = {0, 0, 0};
    ContactChunk ch;
    for (long c0 = q0; c0 < na; c0 += kChunk) {
      const int cn = static_cast<int>(std::min<long>(kChunk, na - c0));
      for (int u = 0; u < cn; ++u) {  // (a) gather
        const long q = active[c0 + u];
        const int i = pr[q].i, j = pr[q].j;
        ch.dx[u] = x[j] + pr[q].sx - x[i];  // as in pass 1
        ch.dy[u] = y[j] + pr[q].sy - y[i];
        ch.dz[u] = z[j] - z[i];
        ch.sumR[u] = R[i] + R[j];
        ch.rmin[u] = std::min(R[i], R[j]);
        ch.Ri[u] = R[i];
        ch.Rj[u] = R[j];
        ch.dvx[u] = vx[i] - vx[j];
        ch.dvy[u] = vy[i] - vy[j];
        ch.dvz[u] = vz[i] - vz[j];
        ch.swx[u] = R[i] * wx[i] + R[j] * wx[j];
        ch.swy[u] = R[i] * wy[i] + R[j] * wy[j];
        ch.swz[u] = R[i] * wz[i] + R[j] * wz[j];
        ch.wrx[u] = wx[i] - wx[j];
        ch.wry[u] = wy[i] - wy[j];
        ch.wrz[u] = wz[i] - wz[j];
        ch.ks[u] = pr[q].ks;
        ch.damp[u] = pr[q].damp;
        ch.rr[u] = pr[q].rr;
        ch.was[u] = touch[q];
        const ContactHistory& h = hist[q];
        ch.s0[u] = h.s[0]; ch.s1[u] = h.s[1]; ch.s2[u] = h.s[2];
        ch.r0[u] = h.r[0]; ch.r1[u] = h.r[1]; ch.r2[u] = h.r[2];
        ch.hq[u] = h.q;
      }
      maxov = std::max(maxov, contact_law_common(kc, edges, cn, ch));  // (b)
      for (int u = 0; u < cn; ++u) {  // (b') the rare ones again, with every branch
        if (!ch.rare[u]) continue;
        double nrm[3], ov, vrel[3], wrel[3];
        chunk_contact_geometry(ch, u, nrm, ov, vrel, wrel);
        ContactHistory h = ch.history_in(u);
        double F[3], M[3];
        contact_kernel(kc, nrm, ov, vrel, wrel, ch.ks[u], ch.damp[u], ch.rr[u], edges,
                       ch.was[u] != 0, h, F, M);
        ch.set_outputs(u, nrm, h, F, M);
      }
      for (int u = 0; u < cn; ++u) {  // (c) results back to the pairs, i's rows summed
        const long q = active[c0 + u];
        const int i = pr[q].i;
        if (i != cur) {
          for (int c = 0; c < 3; ++c) {
            row_sum[6 * cur + c] = Fi[c];
            row_sum[6 * cur + 3 + c] = Ti[c];
            Fi[c] = Ti[c] = 0.0;
          }
          cur = i;
        }
        hist[q] = ContactHistory{{ch.os0[u], ch.os1[u], ch.os2[u]},
                                 {ch.or0[u], ch.or1[u], ch.or2[u]}, ch.oq[u]};
        PairList::Result& o = res[q];
        o.f[0] = ch.fx[u]; o.f[1] = ch.fy[u]; o.f[2] = ch.fz[u];
        o.tj[0] = ch.tjx[u]; o.tj[1] = ch.tjy[u]; o.tj[2] = ch.tjz[u];
        Fi[0] += ch.fx[u]; Fi[1] += ch.fy[u]; Fi[2] += ch.fz[u];
        Ti[0] += ch.tix[u]; Ti[1] += ch.tiy[u]; Ti[2] += ch.tiz[u];
        touch[q] = 1;
      }
    }
    if (cur >= 0)
      for (int c = 0; c < 3; ++c) {
        row_sum[6 * cur + c] = Fi[c];
        row_sum[6 * cur + 3 + c] = Ti[c];
      }
#pragma omp barrier
    // Accumulate per particle in pair order (its rows' sum, then its columns): fixed
    // summation order. Pairs not touching hold zero results (adding +0.0 changes no sum).
#pragma omp for schedule(static)
    for (long b = 0; b < nb; ++b) {
      const long kend = std::min(n, (b + 1) * kBlock);
      for (long k = b * kBlock; k < kend; ++k) {
        if (sleeping && asleep[k]) continue;  // held fixed; its force is refreshed when tested (refresh_force)
        if (p_.lofted[k] || p_.frozen[k]) {  // fixed: their forces move nothing
          p_.fx[k] = p_.fy[k] = p_.fz[k] = p_.tx[k] = p_.ty[k] = p_.tz[k] = 0;
          continue;
        }
        double F[3] = {row_sum[6 * k], row_sum[6 * k + 1], row_sum[6 * k + 2]};
        double T[3] = {row_sum[6 * k + 3], row_sum[6 * k + 4], row_sum[6 * k + 5]};
        for (std::size_t c = contacts_.pairs.col_start[k]; c < contacts_.pairs.col_start[k + 1]; ++c) {
          const std::size_t q = contacts_.pairs.col_pairs[c];
          for (int a = 0; a < 3; ++a) {
            F[a] -= res[q].f[a];
            T[a] += res[q].tj[a];
          }
        }
        // Floor: a wall of infinite mass and radius (mu = m_i, R_r = R_i), n = -z.
        if (has_floor && z[k] < R[k]) {
          const double nrm[3] = {0, 0, -1};
          const double ov = R[k] - z[k];
          const double vrel[3] = {vx[k] - R[k] * wy[k], vy[k] + R[k] * wx[k], vz[k]};
          const double wrel[3] = {wx[k], wy[k], wz[k]};
          double Ff[3], M[3];
          const PairScale fs = pair_scale(m[k], mu_ref);
          contact_kernel(kc, nrm, ov, vrel, wrel, fs.stiffness, fs.damping, R[k], edges,
                         contacts_.floor_touch[k] != 0, contacts_.floor_history[k], Ff, M);
          for (int a = 0; a < 3; ++a) {
            F[a] += Ff[a];
            T[a] += M[a];
          }
          cross_add(nrm, Ff, R[k], T);
          contacts_.floor_touch[k] = 1;
          maxov = std::max(maxov, ov / R[k]);
        } else if (contacts_.floor_touch[k]) {
          contacts_.floor_history[k] = ContactHistory{{0, 0, 0}, {0, 0, 0}, 0};
          contacts_.floor_touch[k] = 0;
        }
        p_.fx[k] = F[0];
        p_.fy[k] = F[1];
        p_.fz[k] = F[2];
        p_.tx[k] = T[0];
        p_.ty[k] = T[1];
        p_.tz[k] = T[2];
        if (kick) {  // second half kick of the step, fused here to save a pass and a barrier
          const double hm = hdt / m[k], hI = hdt / p_.inertia[k];
          p_.vx[k] += hm * F[0] + hdt * (sg ? kgx + sgx[k] : kgx);
          p_.vy[k] += hm * F[1] + hdt * (sg ? kgy + sgy[k] : kgy);
          p_.vz[k] += hm * F[2] + hdt * (sg ? kgz + sgz[k] : kgz);
          p_.wx[k] += hI * T[0];
          p_.wy[k] += hI * T[1];
          p_.wz[k] += hI * T[2];
        }
      }
    }
    maxov_of[static_cast<std::size_t>(tid)] = std::max(maxov_of[static_cast<std::size_t>(tid)], maxov);
  }
  max_overlap_ = *std::max_element(maxov_of.begin(), maxov_of.end());
}

void DemSystem::refresh_force(std::size_t k) {
  const KernelConstants kc = kernel_constants(params_, c_, 0.0);  // springs not advanced
  const Particles& p = p_;
  double F[3] = {0, 0, 0}, T[3] = {0, 0, 0};
  // One pair as compute_forces evaluates it (n from i to j, the velocities predicted for the
  // step's end), its force and couple added to k's sums with k's sign and lever.
  auto add_pair = [&](std::size_t q) {
    const PairList::Pair& pr = contacts_.pairs.pairs[q];
    const std::size_t i = static_cast<std::size_t>(pr.i), j = static_cast<std::size_t>(pr.j);
    const double d[3] = {p.x[j] + pr.sx - p.x[i], p.y[j] + pr.sy - p.y[i], p.z[j] - p.z[i]};
    const double sumR = p.radius[i] + p.radius[j];
    const double dist = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(dist < sumR)) return;
    const double n[3] = {d[0] / dist, d[1] / dist, d[2] / dist};
    const double sw[3] = {p.radius[i] * pwx_[i] + p.radius[j] * pwx_[j], p.radius[i] * pwy_[i] + p.radius[j] * pwy_[j],
                          p.radius[i] * pwz_[i] + p.radius[j] * pwz_[j]};
    const double vrel[3] = {pvx_[i] - pvx_[j] + sw[1] * n[2] - sw[2] * n[1],
                            pvy_[i] - pvy_[j] + sw[2] * n[0] - sw[0] * n[2],
                            pvz_[i] - pvz_[j] + sw[0] * n[1] - sw[1] * n[0]};
    const double wrel[3] = {pwx_[i] - pwx_[j], pwy_[i] - pwy_[j], pwz_[i] - pwz_[j]};
    ContactHistory h = contacts_.pairs.history[q];
    double Fc[3], M[3];
    contact_kernel(kc, n, sumR - dist, vrel, wrel, pr.ks, pr.damp, pr.rr, false, contacts_.pairs.touching[q] != 0, h, Fc, M);
    const double sign = (i == k) ? 1.0 : -1.0, lever = p.radius[k];
    for (int a = 0; a < 3; ++a) {
      F[a] += sign * Fc[a];
      T[a] += sign * M[a];
    }
    cross_add(n, Fc, lever, T);  // (R_i n) x F on i, (-R_j n) x (-F) on j: the same sign
  };
  for (std::size_t q = contacts_.pairs.row_start[k]; q < contacts_.pairs.row_start[k + 1]; ++q) add_pair(q);
  for (std::size_t c = contacts_.pairs.col_start[k]; c < contacts_.pairs.col_start[k + 1]; ++c) add_pair(contacts_.pairs.col_pairs[c]);
  if (params_.floor && p.z[k] < p.radius[k]) {
    const double n[3] = {0, 0, -1};
    const double R = p.radius[k];
    const double vrel[3] = {pvx_[k] - R * pwy_[k], pvy_[k] + R * pwx_[k], pvz_[k]};
    const double wrel[3] = {pwx_[k], pwy_[k], pwz_[k]};
    ContactHistory h = contacts_.floor_history[k];
    double Fc[3], M[3];
    const PairScale fs = pair_scale(p.mass[k], c_.mu_ref);
    contact_kernel(kc, n, R - p.z[k], vrel, wrel, fs.stiffness, fs.damping, R, false, contacts_.floor_touch[k] != 0, h, Fc, M);
    for (int a = 0; a < 3; ++a) {
      F[a] += Fc[a];
      T[a] += M[a];
    }
    cross_add(n, Fc, R, T);
  }
  p_.fx[k] = F[0]; p_.fy[k] = F[1]; p_.fz[k] = F[2];
  p_.tx[k] = T[0]; p_.ty[k] = T[1]; p_.tz[k] = T[2];
}

void DemSystem::step(long n) {
  for (long s = 0; s < n; ++s) step_once();
}

namespace {
/// The first half kick and the drift of particles [k0, kend) (fixed[k - k0] != 0: a lofted
/// or frozen particle, left as it is), and the velocities at the step's end predicted for the
/// force evaluation (pv, pw). One loop without branches (selects), over raw pointers, with
/// `GCC ivdep` (no aliasing; local __restrict pointers instead stop g++ 12 from vectorising
/// at all), so that it vectorises; kSelfGravity adds g_self (a template flag: a branch in the loop, or adding
/// zeros, would stop the vectorisation or touch the bits).
struct KickDrift {
  double *x, *y, *z, *vx, *vy, *vz, *wx, *wy, *wz, *pvx, *pvy, *pvz, *pwx, *pwy, *pwz;
  const double *fx, *fy, *fz, *tx, *ty, *tz, *m, *I, *sgx, *sgy, *sgz;
};
template <bool kSelfGravity>
void kick_drift(const KickDrift& a, long k0, long kend, const double* fixed, double dt,
                double g0x, double g0y, double g0z) {
  const double hdt = 0.5 * dt;
  double* x = a.x; double* y = a.y; double* z = a.z;
  double* vx = a.vx; double* vy = a.vy; double* vz = a.vz;
  double* wx = a.wx; double* wy = a.wy; double* wz = a.wz;
  double* pvx = a.pvx; double* pvy = a.pvy; double* pvz = a.pvz;
  double* pwx = a.pwx; double* pwy = a.pwy; double* pwz = a.pwz;
  const double* fx = a.fx; const double* fy = a.fy;
  const double* fz = a.fz; const double* tx = a.tx;
  const double* ty = a.ty; const double* tz = a.tz;
  const double* m = a.m; const double* I = a.I;
  const double* sgx = a.sgx; const double* sgy = a.sgy;
  const double* sgz = a.sgz;
#pragma GCC ivdep
  for (long k = k0; k < kend; ++k) {
    const bool keep = fixed[k - k0] != 0.0;
    const double im = 1.0 / m[k], iI = 1.0 / I[k];
    double ax = fx[k] * im + g0x, ay = fy[k] * im + g0y, az = fz[k] * im + g0z;
    if constexpr (kSelfGravity) {
      ax += sgx[k];
      ay += sgy[k];
      az += sgz[k];
    }
    const double bx = tx[k] * iI, by = ty[k] * iI, bz = tz[k] * iI;
    const double ux = vx[k] + hdt * ax, uy = vy[k] + hdt * ay, uz = vz[k] + hdt * az;
    const double ox = wx[k] + hdt * bx, oy = wy[k] + hdt * by, oz = wz[k] + hdt * bz;
    pvx[k] = keep ? pvx[k] : ux + hdt * ax;
    pvy[k] = keep ? pvy[k] : uy + hdt * ay;
    pvz[k] = keep ? pvz[k] : uz + hdt * az;
    pwx[k] = keep ? pwx[k] : ox + hdt * bx;
    pwy[k] = keep ? pwy[k] : oy + hdt * by;
    pwz[k] = keep ? pwz[k] : oz + hdt * bz;
    x[k] = keep ? x[k] : x[k] + dt * ux;
    y[k] = keep ? y[k] : y[k] + dt * uy;
    z[k] = keep ? z[k] : z[k] + dt * uz;
    vx[k] = keep ? vx[k] : ux;
    vy[k] = keep ? vy[k] : uy;
    vz[k] = keep ? vz[k] : uz;
    wx[k] = keep ? wx[k] : ox;
    wy[k] = keep ? wy[k] : oy;
    wz[k] = keep ? wz[k] : oz;
  }
}
}  // namespace

void DemSystem::step_once() {
  const double dt = c_.dt;
  const long n = static_cast<long>(size());
  const long nb = block_count(size());
  const double skin2 = 0.25 * params_.skin * params_.skin;
  const double ceiling = params_.ceiling;
  std::vector<double>& mom = scratch_;
  mom.assign(4 * static_cast<std::size_t>(nb), 0.0);
  const bool sg = gravity_.on();
  double maxd2 = 0;
  long newly_lofted = 0;
  Particles& p = p_;
  const double g0x = g_last_.x(), g0y = g_last_.y(), g0z = g_last_.z();
  // Sleepers are held fixed only while the active set is on (a loaded file keeps its flags).
  const bool sleeping = active_.enabled();
  const std::uint8_t* zz = active_.asleep.data();
  const KickDrift kd{p.x.data(), p.y.data(), p.z.data(), p.vx.data(), p.vy.data(), p.vz.data(),
                     p.wx.data(), p.wy.data(), p.wz.data(), pvx_.data(), pvy_.data(),
                     pvz_.data(), pwx_.data(), pwy_.data(), pwz_.data(), p.fx.data(),
                     p.fy.data(), p.fz.data(), p.tx.data(), p.ty.data(), p.tz.data(),
                     p.mass.data(), p.inertia.data(), sg ? gravity_.x.data() : nullptr,
                     sg ? gravity_.y.data() : nullptr, sg ? gravity_.z.data() : nullptr};
#pragma omp parallel for schedule(static) num_threads(threads()) reduction(max : maxd2) \
    reduction(+ : newly_lofted)
  for (long b = 0; b < nb; ++b) {
    double P[3] = {0, 0, 0};
    double Wsg = 0;  // sum m v_half . g_self: the self-gravity's work rate
    const long kend = std::min(n, (b + 1) * kBlock);
    // The kick and drift first, vectorised (kick_drift), then the block's sums and the
    // lofting test in a scalar loop. (The flags are bytes; copied to 64-bit values first, or
    // g++ 12 does not vectorise the loop.)
    const long k0 = b * kBlock;
    double fixed_flag[kBlock];
    for (long k = k0; k < kend; ++k) fixed_flag[k - k0] = (p.lofted[k] | p.frozen[k] | (sleeping && zz[k])) ? 1.0 : 0.0;
    if (sg)
      kick_drift<true>(kd, k0, kend, fixed_flag, dt, g0x, g0y, g0z);
    else
      kick_drift<false>(kd, k0, kend, fixed_flag, dt, g0x, g0y, g0z);
    for (long k = k0; k < kend; ++k) {
      if (p.lofted[k] || p.frozen[k] || (sleeping && zz[k])) continue;
      P[0] += p.mass[k] * p.vx[k]; P[1] += p.mass[k] * p.vy[k]; P[2] += p.mass[k] * p.vz[k];
      if (sg) Wsg += p.mass[k] * (p.vx[k] * gravity_.x[k] + p.vy[k] * gravity_.y[k] + p.vz[k] * gravity_.z[k]);
      const double ddx = p.x[k] - xref_[k], ddy = p.y[k] - yref_[k], ddz = p.z[k] - zref_[k];
      maxd2 = std::max(maxd2, ddx * ddx + ddy * ddy + ddz * ddz);
      if (p.z[k] > ceiling) {
        // Lofted: counted (lofted_count), frozen where it crossed, out of the contact search.
        p.lofted[k] = 1;
        p.vx[k] = p.vy[k] = p.vz[k] = p.wx[k] = p.wy[k] = p.wz[k] = 0;
        pvx_[k] = pvy_[k] = pvz_[k] = pwx_[k] = pwy_[k] = pwz_[k] = 0;
        ++newly_lofted;
      }
    }
    mom[4 * b] = P[0]; mom[4 * b + 1] = P[1]; mom[4 * b + 2] = P[2]; mom[4 * b + 3] = Wsg;
  }
  if (!(maxd2 < 1e300))  // NaN or Inf positions
    throw DemStabilityError("DEM state became non-finite at t = " + std::to_string(t_) +
                            " s (step " + std::to_string(nstep_) +
                            "): the run is unstable; use a smaller dt (steps_per_collision >= 30)"
                            " or a larger k_n (expected_speed)");
  if (maxd2 > skin2 || newly_lofted > 0) rebuild();
  t_ += dt;
  ++nstep_;
  const Vec3 g = accel_(t_);
  compute_forces(dt, &g);
  // Work of the external field over the step: (mean g) . (sum m v_half) dt.
  // The self-gravity is held fixed over the step (it changes only at rebuilds), so its work
  // is sum m v_half . g_self dt, from the same half-step velocities.
  Vec3 P = Vec3::Zero();
  double Wsg = 0;
  for (long b = 0; b < nb; ++b) {
    P += Vec3(mom[4 * b], mom[4 * b + 1], mom[4 * b + 2]);
    Wsg += mom[4 * b + 3];
  }
  const double dW = 0.5 * (g + g_last_).dot(P) * dt + Wsg * dt;
  energy_.add_work(dW);
  g_last_ = g;
  if (max_overlap_ > params_.overlap_stop_fraction) overlap_failure();
  if (active_.enabled()) {
    wake_touched_sleepers();
    if (nstep_ % active_.options.check_interval == 0) update_active_set();
  }
  if (nstep_ % params_.energy_check_interval == 0) check_energy();
  if (threads_ == 0 && size() >= 2048) tuner_.step_done();
}

void DemSystem::overlap_failure() const {
  // Find the first offending contact (serial: only on failure).
  std::ostringstream m;
  m.precision(4);
  const double lim = params_.overlap_stop_fraction;
  std::string who = "?";
  double worst = 0;
  for (std::size_t q = 0; q < contacts_.pairs.size(); ++q) {
    const auto& pr = contacts_.pairs.pairs[q];
    if (!contacts_.pairs.touching[q]) continue;
    const double dx = p_.x[pr.j] + pr.sx - p_.x[pr.i], dy = p_.y[pr.j] + pr.sy - p_.y[pr.i],
                 dz = p_.z[pr.j] - p_.z[pr.i];
    const double ov = p_.radius[pr.i] + p_.radius[pr.j] - std::sqrt(dx * dx + dy * dy + dz * dz);
    const double r = ov / std::min(p_.radius[pr.i], p_.radius[pr.j]);
    if (r > worst) {
      worst = r;
      who = "particles " + std::to_string(pr.i) + " and " + std::to_string(pr.j);
    }
  }
  for (std::size_t k = 0; k < size(); ++k) {
    if (!contacts_.floor_touch[k]) continue;
    const double r = (p_.radius[k] - p_.z[k]) / p_.radius[k];
    if (r > worst) {
      worst = r;
      who = "particle " + std::to_string(k) + " and the floor";
    }
  }
  m << "DEM overlap limit exceeded at t = " << t_ << " s (step " << nstep_ << "): overlap of "
    << who << " is " << 100.0 * worst << "% of the smaller radius (limit "
    << 100.0 * lim << "%, overlap_stop_fraction). The contacts are too soft for the impact "
    << "speeds or the step too long: increase k_n (expected_speed) or use a smaller dt "
    << "(steps_per_collision >= 30). Now k_n = " << c_.k_n << " N/m, dt = " << c_.dt << " s.";
  throw DemStabilityError(m.str());
}

void DemSystem::check_energy() {
  // Contacts only dissipate (dashpots, capped springs), so E_mech - E0 - W_ext should never
  // be positive beyond the integrator's bounded O((omega dt)^2) fluctuation of the contact
  // energy (about 1% at N = 30). Growth beyond `energy_growth_tolerance` of the energy scale
  // (E0 plus all work exchanged with the field) is an instability.
  const double e = kinetic_energy() + elastic_energy();
  const double scale = energy_.scale();
  const double growth = energy_.growth(e);
  if (!std::isfinite(e) || growth > params_.energy_growth_tolerance * scale + 1e-300) {
    std::ostringstream m;
    m.precision(4);
    m << "DEM energy growth detected at t = " << t_ << " s (step " << nstep_
      << "): mechanical energy " << e << " J exceeds initial " << energy_.reference
      << " J plus external work " << energy_.work << " J by " << growth << " J (tolerance "
      << params_.energy_growth_tolerance << " of " << scale
      << " J). The integration is unstable: use a smaller dt (steps_per_collision >= 30) "
      << "or a larger k_n (expected_speed). Now k_n = " << c_.k_n << " N/m, dt = " << c_.dt
      << " s.";
    if (active_.enabled())
      m << " Active set on: " << active_.tally.sleeps << " sleeps (their kinetic energy, "
        << active_.tally.slept_kinetic_energy << " J, booked as work), " << active_.tally.touch_wakes << " wakes by touch, " << active_.tally.drive_wakes
        << " by the drive, whose half kicks gave " << active_.tally.wake_kick_energy << " J.";
    throw DemStabilityError(m.str());
  }
}

double DemSystem::translational_kinetic_energy() const {
  double e = 0;
  for (std::size_t k = 0; k < size(); ++k)
    e += 0.5 * p_.mass[k] * (p_.vx[k] * p_.vx[k] + p_.vy[k] * p_.vy[k] + p_.vz[k] * p_.vz[k]);
  return e;
}

double DemSystem::rotational_kinetic_energy() const {
  double e = 0;
  for (std::size_t k = 0; k < size(); ++k)
    e += 0.5 * p_.inertia[k] * (p_.wx[k] * p_.wx[k] + p_.wy[k] * p_.wy[k] + p_.wz[k] * p_.wz[k]);
  return e;
}

double DemSystem::elastic_energy() const {
  const double b = params_.beta;
  double kn = c_.k_n, kt = c_.k_t;  // the pair's, set before each term
  auto springs = [&](const ContactHistory& h, double Rr) {
    const double bR2 = b * b * Rr * Rr;
    return 0.5 * kt * (h.s[0] * h.s[0] + h.s[1] * h.s[1] + h.s[2] * h.s[2]) +
           0.5 * kn * bR2 * (h.r[0] * h.r[0] + h.r[1] * h.r[1] + h.r[2] * h.r[2]) +
           0.5 * 2.0 * kt * bR2 * h.q * h.q;
  };
  double e = 0;
  for (std::size_t q = 0; q < contacts_.pairs.size(); ++q) {
    if (!contacts_.pairs.touching[q]) continue;
    const auto& pr = contacts_.pairs.pairs[q];
    const double Ri = p_.radius[pr.i], Rj = p_.radius[pr.j];
    const double dx = p_.x[pr.j] + pr.sx - p_.x[pr.i], dy = p_.y[pr.j] + pr.sy - p_.y[pr.i],
                 dz = p_.z[pr.j] - p_.z[pr.i];
    const double ov = std::max(0.0, Ri + Rj - std::sqrt(dx * dx + dy * dy + dz * dz));
    kn = c_.k_n * pr.ks;
    kt = c_.k_t * pr.ks;
    e += 0.5 * kn * ov * ov + springs(contacts_.pairs.history[q], Ri * Rj / (Ri + Rj));
  }
  for (std::size_t k = 0; k < size(); ++k) {
    if (!contacts_.floor_touch[k]) continue;
    const double ov = std::max(0.0, p_.radius[k] - p_.z[k]);
    const double ks = pair_scale(p_.mass[k], c_.mu_ref).stiffness;
    kn = c_.k_n * ks;
    kt = c_.k_t * ks;
    e += 0.5 * kn * ov * ov + springs(contacts_.floor_history[k], p_.radius[k]);
  }
  return e;
}

}  // namespace tidesurf::dem
