// The contact law of docs/design.md "DEM patch", for one contact, inline for the hot loops.
// Conventions: n is the unit vector from particle i towards its partner j (for the floor,
// n = -z); `vrel` is the velocity of i's contact point relative to j's; `wrel` = w_i - w_j.
// The returned force acts on i (j gets its negative); the returned couple (rolling + twisting)
// acts on i (j gets its negative); the caller adds the lever torques of the force.
#pragma once

#include <cmath>

namespace tidesurf::dem {

/// Per-contact memory: springs with history. Zero when the pair is not touching.
struct ContactHistory {
  double s[3];  ///< m, tangential spring displacement (in the tangent plane)
  double r[3];  ///< rad, rolling spring angle (tangent-plane vector)
  double q;     ///< rad, twisting spring angle about n
};

/// Material constants the kernel needs (copied from DemParams/ContactConstants once).
struct KernelConstants {
  double k_n, k_t;        ///< N/m
  double alpha_n, alpha_t;///< dashpot C = alpha sqrt(mu)
  double mu_s, mu_r, mu_t, beta;
  double dt;
};

/// Bumped whenever the contact law's results change, and part of every bed, checkpoint and
/// patch-unit key, so nothing computed under an earlier law is reused. 2: a capped spring
/// keeps its stretch instead of storing the dashpot's share of the capped force (12-21).
constexpr int kContactLawRevision = 2;

namespace detail {
inline double dot3(const double* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
/// Removes the n-component of a history vector h and restores its former length, i.e.
/// rotates the spring with the contact frame (n changes slowly over a step).
/// The rescale (a division and a square root on the critical path) is skipped when the
/// length would change by less than 1e-8 relative (|h.n|^2 < 2e-8 |h|^2), the common case
/// of a slowly turning contact. kCommonOnly: the rescale is not done but flagged in `rare`
/// (see contact_kernel_t).
template <bool kCommonOnly>
inline void project_keep_length(double* h, const double* n, bool& rare) {
  const double old2 = dot3(h, h);
  const double hn = dot3(h, n);
  if constexpr (kCommonOnly) {
    // Branch-free (selects), so that a loop of it vectorises: the same values as below.
    const bool nonzero = old2 != 0.0;
    h[0] = nonzero ? h[0] - hn * n[0] : h[0];
    h[1] = nonzero ? h[1] - hn * n[1] : h[1];
    h[2] = nonzero ? h[2] - hn * n[2] : h[2];
    rare |= nonzero & !(hn * hn < 2e-8 * old2);
  } else {
    if (old2 == 0.0) return;
    h[0] -= hn * n[0];
    h[1] -= hn * n[1];
    h[2] -= hn * n[2];
    if (hn * hn < 2e-8 * old2) return;
    const double new2 = dot3(h, h);
    if (new2 > 0.0) {
      const double s = std::sqrt(old2 / new2);
      h[0] *= s;
      h[1] *= s;
      h[2] *= s;
    }
  }
}
/// Linear spring with history plus dashpot, Coulomb-capped: F = -k h - C u, |F| <= cap.
/// When capped, F is scaled to the cap and the spring keeps its stretch, shortened to cap/k
/// if longer: it stores at most cap^2/(2k) and never more than the relative motion gave it,
/// so a contact only dissipates. (Rescaling the spring to carry the whole capped force,
/// h = -F/k, as before revision 2, stored the dashpot's share as spring energy: +37 % of a
/// collision's energy in DemContact.FrictionalCollisionsNeverGainEnergy. LAMMPS sets
/// h = -(F + C u)/k.) kCommonOnly: a capped spring is flagged in `rare` instead.
template <bool kCommonOnly>
inline void capped_spring(double* h, const double* u, double k, double C, double cap,
                          double* F, bool& rare) {
  F[0] = -k * h[0] - C * u[0];
  F[1] = -k * h[1] - C * u[1];
  F[2] = -k * h[2] - C * u[2];
  const double f2 = dot3(F, F);
  if constexpr (kCommonOnly) {
    rare |= f2 > cap * cap;
  } else if (f2 > cap * cap) {
    const double s = (f2 > 0.0) ? cap / std::sqrt(f2) : 0.0;
    for (int a = 0; a < 3; ++a) F[a] *= s;
    const double h2 = dot3(h, h), hmax = cap / k;
    if (h2 > hmax * hmax) {
      const double r = hmax / std::sqrt(h2);
      for (int a = 0; a < 3; ++a) h[a] *= r;
    }
  }
}
}  // namespace detail

/// Covered fraction f of the kick window [t - dt/2, t + dt/2] at a contact's first and last
/// overlapping step. Leapfrog applies F(t) over the whole window; a contact that starts or
/// ends inside it (or inside the neighbouring window, which never sees it) is over- or
/// under-counted by up to half a step of dashpot impulse: a restitution error up to about
/// zeta pi / N (2% at N = 30) that depends on the phase of the collision. With the overlap
/// rate xdot (> 0 approaching) the contact spans [t - x/xdot, ...) or (..., t + x/|xdot|], so
/// f = 1/2 + x/(|xdot| dt), in [1/2, 3/2]. It applies only to a new, approaching contact or
/// a separating one due to end before the next step (x < |xdot| dt); otherwise f = 1
/// (resting contacts are never affected: their x >> |xdot| dt). Returns 0 for "no edge".
inline double edge_fraction(double x, double xdot, double dt, bool was_touching) {
  const double reach = std::fabs(xdot) * dt;
  if (!(x < reach)) return 0.0;
  if (xdot > 0 && was_touching) return 0.0;
  return 0.5 + x / reach;
}

/// Computes the contact force and couple on i for overlap `x` > 0.
/// `ks`, `damp`: the pair's stiffness and dashpot factors (PairScale in dem_params.hpp; 1 and
/// sqrt(reduced mass) for a constant k_n), `Rr` = R_i R_j/(R_i + R_j) (R_i for the floor).
/// `edges`: apply the first/last-step correction (edge_fraction), with `was_touching` the
/// pair's state at the previous evaluation. Updates the history `h`.
/// Returns |F_n| (the uncorrected normal force magnitude, used by the caps).
///
/// kCommonOnly = true is the common case only, for vectorised loops: a contact that needs one
/// of the rare branches (an edge step, a spring rescale, a capped spring or twist) sets
/// `rare` and its F, M and h are then not valid: the caller evaluates it again with
/// kCommonOnly = false from the same inputs. Both forms run the same operations on the
/// common path, so the results are the same bits. (Vectorised with every branch, each
/// contact would pay for the square roots and divisions of all the rare paths.)
template <bool kCommonOnly>
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline double contact_kernel_t(const KernelConstants& c, const double* n, double x,
                               const double* vrel, const double* wrel, double ks, double damp,
                               double Rr, bool edges, bool was_touching, ContactHistory& h,
                               double* F, double* M, bool& rare) {
  using detail::dot3;
  const double kn = c.k_n * ks, kt = c.k_t * ks;  // ks = 1 exactly for a constant k_n
  const double Cn = c.alpha_n * damp;
  const double Ct = c.alpha_t * damp;
  // Normal: F_n = -(k_n x + C_n v_n) n on i, v_n > 0 when approaching.
  const double vn = dot3(vrel, n);
  const double fn = kn * x + Cn * vn;
  const double fn_abs = std::fabs(fn);
  // Edge steps: the dashpot (about constant over the window) is weighted by f; the spring
  // force, a ramp from 0, by its exact integral k |xdot| (f dt)^2 / 2 over the step.
  double w = 1.0, fn_applied = fn;
  if constexpr (kCommonOnly) {  // edge_fraction > 0, without its division
    rare |= edges & (x < std::fabs(vn) * c.dt) & !((vn > 0) & was_touching);
  } else {
    const double f = edges ? edge_fraction(x, vn, c.dt, was_touching) : 0.0;
    if (f > 0.0) {
      w = f;
      fn_applied = 0.5 * kn * std::fabs(vn) * f * f * c.dt + f * Cn * vn;
    }
  }
  // Tangential spring with history.
  double ut[3] = {vrel[0] - vn * n[0], vrel[1] - vn * n[1], vrel[2] - vn * n[2]};
  detail::project_keep_length<kCommonOnly>(h.s, n, rare);
  for (int a = 0; a < 3; ++a) h.s[a] += ut[a] * c.dt;
  double Ft[3];
  detail::capped_spring<kCommonOnly>(h.s, ut, kt, Ct, c.mu_s * fn_abs, Ft, rare);
  F[0] = -fn_applied * n[0] + w * Ft[0];
  F[1] = -fn_applied * n[1] + w * Ft[1];
  F[2] = -fn_applied * n[2] + w * Ft[2];
  // Rolling and twisting: angular springs on the relative rotation, lever beta R_r.
  const double bR = c.beta * Rr;
  const double bR2 = bR * bR;
  const double wq = dot3(wrel, n);
  double wr[3] = {wrel[0] - wq * n[0], wrel[1] - wq * n[1], wrel[2] - wq * n[2]};
  detail::project_keep_length<kCommonOnly>(h.r, n, rare);
  for (int a = 0; a < 3; ++a) h.r[a] += wr[a] * c.dt;
  double Mr[3];
  detail::capped_spring<kCommonOnly>(h.r, wr, kn * bR2, Cn * bR2, c.mu_r * bR * fn_abs, Mr,
                                   rare);
  // Twisting: scalar spring about n, k_q = 2 k_t (beta R_r)^2, C_q = 2 C_t (beta R_r)^2.
  h.q += wq * c.dt;
  const double kq = 2.0 * kt * bR2;
  const double Cq = 2.0 * Ct * bR2;
  const double capq = c.mu_t * c.mu_s * bR * fn_abs;
  double mq = -kq * h.q - Cq * wq;
  if constexpr (kCommonOnly) {
    rare |= std::fabs(mq) > capq;
  } else if (std::fabs(mq) > capq) {
    mq = (mq > 0 ? capq : -capq);
    if (std::fabs(h.q) * kq > capq) h.q = (h.q > 0 ? capq : -capq) / kq;
  }
  M[0] = w * (Mr[0] + mq * n[0]);
  M[1] = w * (Mr[1] + mq * n[1]);
  M[2] = w * (Mr[2] + mq * n[2]);
  return fn_abs;
}

/// The full contact law (every branch): see contact_kernel_t.
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline double contact_kernel(const KernelConstants& c, const double* n, double x,
                             const double* vrel, const double* wrel, double ks, double damp,
                             double Rr, bool edges, bool was_touching, ContactHistory& h,
                             double* F, double* M) {
  bool rare = false;
  return contact_kernel_t<false>(c, n, x, vrel, wrel, ks, damp, Rr, edges, was_touching, h, F, M,
                                 rare);
}

}  // namespace tidesurf::dem
