// Earth's tidal (differential) acceleration at a point of the body. Header-only so that any
// family (spin tests, surface components, benches) can use it without a link dependency.
//
// Exact form (docs/design.md, Tide):  a_t = GM_E [ (R - r)/|R - r|^3 - R/|R|^3 ]
//   R: Earth's position in the body frame (m), r: field point in the body frame (m).
// Written naively, both terms are ~GM_E/|R|^2 and their difference is ~|r|/|R| of that, so
// for |r|/|R| = 1e-6 half of the double's digits cancel. tide_exact() regroups it as
//   a_t = GM_E/|R|^3 [ R f(s) - r (1 + f(s)) ],  1 + s = |R - r|^2/|R|^2,
//   f(s) = (1+s)^(-3/2) - 1 = expm1(-1.5 log1p(s)),  s = (|r|^2 - 2 R.r)/|R|^2,
// where s and f are computed without cancellation (s from its small terms directly, f by
// expm1/log1p), so the result keeps full relative precision for any |r| << |R|.
//
// Quadrupole form (first term of the expansion in |r|/|R|):
//   a_q = GM_E/|R|^3 [ 3 (R_hat . r) R_hat - r ]
// Its relative error against the exact one is O(|r|/|R|) (the octupole term).
#pragma once

#include <cmath>

#include "framework/math.hpp"

namespace tidesurf {

/// Exact differential tide at body-frame point r from a perturber of gravitational parameter
/// gm (m^3/s^2) at body-frame position R (m). Result in m/s^2.
inline Vec3 tide_exact(const Vec3& R, const Vec3& r, double gm) {
  const double R2 = R.squaredNorm();
  const double s = (r.squaredNorm() - 2.0 * R.dot(r)) / R2;  // |R - r|^2/|R|^2 - 1
  const double f = std::expm1(-1.5 * std::log1p(s));         // (1+s)^(-3/2) - 1
  const double k = gm / (R2 * std::sqrt(R2));                 // gm/|R|^3
  return k * (f * R - (1.0 + f) * r);
}

/// Quadrupole (tidal-tensor) approximation of the same acceleration.
inline Vec3 tide_quadrupole(const Vec3& R, const Vec3& r, double gm) {
  const double Rn = R.norm();
  const Vec3 Rh = R / Rn;
  return gm / (Rn * Rn * Rn) * (3.0 * Rh.dot(r) * Rh - r);
}

enum class TideModel { exact, quadrupole };

inline Vec3 tide(TideModel model, const Vec3& R, const Vec3& r, double gm) {
  return model == TideModel::exact ? tide_exact(R, r, gm) : tide_quadrupole(R, r, gm);
}

}  // namespace tidesurf
