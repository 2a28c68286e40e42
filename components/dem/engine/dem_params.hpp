// Parameters of the soft-sphere DEM engine (pkdgrav SSDEM, Schwartz et al. 2012; rolling and
// twisting after Zhang et al. 2017), and the contact constants derived from them.
// All quantities SI. The contact model itself is the contract in docs/design.md "DEM patch".
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace tidesurf::dem {

/// deg: the seed's friction angle, the cut below which facets are simulated. Kim et al. 2023,
/// Results: "we select 655 surface patches---enough to densely sample the full range of slope
/// variations and initial slopes below the 35$^\circ$ friction angle"; their Table 1 gives the
/// assembly's "Angle of Friction & $\phi_f$ & $35.1^\circ$", and their slope bins span "a
/// range of $[0^{\circ},\ 35^{\circ}]$" (BinEdges::seed).
inline constexpr double kSeedFrictionAngleDeg = 35.0;

/// How the contact stiffness depends on the pair.
enum class ContactLaw {
  /// One k_n for every pair (the overlap rule, or k_n given): C_n ~ sqrt(reduced mass).
  constant_stiffness,
  /// k_n proportional to the reduced mass (one natural frequency for every pair) and
  /// C_t = C_n: reproduces Kim et al. 2023, Table 1, "C_n = C_t in [9.78, 263] kg/s"
  /// (docs/dem.md "The seed's contact").
  seed_table,
};

struct DemParams {
  // ---- box: periodic in x and y, rigid frictional floor at z = 0, open top ----
  double Lx = 8.0;             ///< m, periodic box length along x (patch frame)
  double Ly = 8.0;             ///< m, periodic box length along y
  double ceiling = 30.0;       ///< m, a particle whose centre rises above this is "lofted":
                               ///< counted, frozen and removed from the contact search
  bool floor = true;           ///< rigid plane z = 0 (infinite mass and radius, same model)

  // ---- contact model (docs/design.md: seed-study values) ----
  double eps_n = 0.55;         ///< normal coefficient of restitution, (0, 1]
  double eps_t = 0.55;         ///< tangential "restitution" that sets the tangential dashpot
  double mu_s = 1.0;           ///< static (Coulomb) friction coefficient, >= 0
  double mu_r = 1.05;          ///< rolling friction coefficient, >= 0
  double mu_t = 1.3;           ///< twisting friction coefficient, >= 0
  double beta = 0.7;           ///< shape parameter (contact-patch radius / R_r), > 0

  // ---- stiffness and timestep ----
  ContactLaw contact_law = ContactLaw::constant_stiffness;
  /// kg/s, seed_table only: C_n = C_t of two grains of the smallest radius (the table's
  /// lower end). With eps_n it sets the common natural frequency w0 = C / (2 zeta mu_min).
  double seed_damping_min = 9.78;
  /// m/s, the largest impact speed expected; with max_overlap_fraction it sets k_n by the
  /// overlap rule  k_n = m_max v^2 / (f R_min)^2  (the largest grain hitting the floor at v
  /// overlaps it by exactly f R_min; pair impacts overlap less because mu < m_max).
  double expected_speed = 0.02;
  double max_overlap_fraction = 0.01;  ///< f in the overlap rule
  double k_n = 0.0;            ///< N/m; > 0 overrides the overlap rule
  /// N in dt = (pi/N) sqrt(mu_min / k_n): steps per (undamped) contact of the two smallest
  /// grains. Values below 30 are accepted but warned about by `describe()`.
  double steps_per_collision = 30.0;
  double dt = 0.0;             ///< s; > 0 overrides the rule above

  // ---- neighbour search ----
  /// m, Verlet skin: pairs closer than R_i + R_j + skin are listed; the list is rebuilt when
  /// any particle has moved more than skin/2 since the last build.
  double skin = 0.01;

  // ---- safety stops ----
  /// Stop (throw) when an overlap exceeds this fraction of the smaller radius.
  double overlap_stop_fraction = 0.05;
  /// Stop when the mechanical energy (kinetic + elastic) exceeds the initial one plus the
  /// work of the external acceleration by more than this fraction of the energy scale
  /// (see DemSystem::check_energy). Contacts only dissipate, so growth means instability.
  double energy_growth_tolerance = 0.1;
  int energy_check_interval = 100;  ///< steps between energy checks, >= 1
};

/// Constants derived once from DemParams and the particle radii/masses.
struct ContactConstants {
  double k_n = 0;       ///< N/m, normal stiffness
  double k_t = 0;       ///< N/m, tangential stiffness = 2/7 k_n
  double dt = 0;        ///< s
  /// Dashpots C = alpha * sqrt(mu) per pair (mu = reduced mass), with
  /// alpha = -2 ln(eps) sqrt(k / (pi^2 + ln^2 eps)).
  double alpha_n = 0;
  double alpha_t = 0;
  double m_max = 0, m_min = 0, r_min = 0, r_max = 0;
  /// kg; 0: k_n, k_t hold for every pair. > 0 (seed_table): they are the stiffnesses of a pair
  /// of reduced mass mu_ref, and a pair of reduced mass mu has mu/mu_ref times them.
  double mu_ref = 0;
  std::string rule;     ///< how k_n and dt were obtained, for reports
};

/// A pair's (or a grain's on the floor) factors in the contact law: its stiffnesses are
/// `stiffness` x (k_n, k_t) and its dashpots alpha x `damping`, for reduced mass mu.
struct PairScale {
  double stiffness;  ///< 1 for a constant k_n; mu / mu_ref for the seed table
  double damping;    ///< sqrt(stiffness mu): alpha is computed for the reference k_n
};
inline PairScale pair_scale(double mu, double mu_ref) {
  if (mu_ref > 0) {
    const double s = mu / mu_ref;
    return {s, std::sqrt(s * mu)};
  }
  return {1.0, std::sqrt(mu)};
}

/// "constant_stiffness" / "seed_table"; parse throws std::invalid_argument naming the choices.
const char* to_string(ContactLaw law);
ContactLaw parse_contact_law(const std::string& name);

/// The DEM patch's default engine parameters: DemParams{} with the seed's contact (seed_table,
/// Table 1 of the paper). DemParams{} itself keeps constant_stiffness, which the engine's own
/// tests and the bed builder use (docs/dem.md "The default patch").
inline DemParams seed_contact_params() {
  DemParams p;
  p.contact_law = ContactLaw::seed_table;
  return p;
}

/// A DemParams (or BedSpec) field out of its range; `field` is its name there (e.g. "eps_n").
struct DemParamError : std::invalid_argument {
  DemParamError(const std::string& field_name, const std::string& message)
      : std::invalid_argument(message), field(field_name) {}
  std::string field;
};

/// Validates `p` (throws DemParamError naming the parameter and the valid range).
void validate(const DemParams& p);

/// Derives k_n, dt and the dashpot factors from `p` and the extreme grain sizes.
ContactConstants derive_constants(const DemParams& p, double r_min, double r_max, double m_min,
                                  double m_max);

/// Dashpot factor alpha with C = alpha sqrt(mu): a binary collision of reduced mass mu with
/// linear spring k and dashpot C rebounds with restitution eps exactly (docs/design.md, factor 2).
double dashpot_factor(double k, double eps);

/// Damping ratio zeta = C / (2 sqrt(k mu)) of a collision with restitution eps.
double damping_ratio(double eps);

/// Sets k_t and the dashpot factors of `c` from its k_n and the law (c.mu_ref > 0: the seed
/// table's C_t = C_n).
void complete_constants(ContactConstants& c, const DemParams& p);

}  // namespace tidesurf::dem
