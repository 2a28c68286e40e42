// Verlet pair list built from a cell list, periodic in x and y, open in z.
// Pairs are stored once (i < j), sorted by (i, j), each with the periodic shift to add to
// particle j's position and the contact history of that pair. The order is a pure function of
// the positions, so forces accumulated in pair order do not depend on the thread count.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "components/dem/engine/contact_model.hpp"
#include "components/dem/engine/dem_params.hpp"
#include "components/dem/engine/particles.hpp"

namespace tidesurf::dem {

struct PairList {
  struct Pair {
    std::int32_t i, j;  ///< particle indices, i < j
    double sx, sy;      ///< m, periodic image shift added to j's position
    double ks;          ///< the pair's stiffness factor (PairScale), cached
    double damp;        ///< the pair's dashpot factor (PairScale; sqrt of the reduced mass
                        ///< for a constant k_n), cached
    double rr;          ///< m, R_i R_j / (R_i + R_j) (rolling/twisting lever), cached
  };
  /// Per-pair results of the last evaluation that particle j reads (particle i's share is
  /// summed as the pair is evaluated: the pairs are sorted by i).
  struct Result {
    double f[3];   ///< N, force on i (j gets -f)
    double tj[3];  ///< N m, torque on j
  };
  std::vector<Pair> pairs;
  std::vector<ContactHistory> history;
  std::vector<std::uint8_t> touching;  ///< 1 when the pair overlapped at the last evaluation
  std::vector<Result> result;
  /// Pairs whose first index is k: [row_start[k], row_start[k+1]).
  std::vector<std::size_t> row_start;
  /// Pairs whose second index is k: col_pairs[col_start[k] .. col_start[k+1]), ascending.
  std::vector<std::size_t> col_start;
  std::vector<std::size_t> col_pairs;

  std::size_t size() const { return pairs.size(); }
  /// Rebuilds row_start/col_start/col_pairs and sizes `result` from `pairs` (n particles).
  void index(std::size_t n);
  /// Index of pair (i, j) with i < j, or -1.
  long find(std::int32_t i, std::int32_t j) const;
};

/// Every contact of the bed: the pair list, whose touching pairs are the grain contacts, and
/// the floor's contact with each grain, with their spring histories (in checkpoints).
struct Contacts {
  PairList pairs;
  std::vector<ContactHistory> floor_history;  ///< per grain, zero while off the floor
  std::vector<std::uint8_t> floor_touch;      ///< per grain, 1 when it touched the floor at the last evaluation

  std::size_t touching_count() const;  ///< touching particle pairs
  std::size_t floor_count() const;     ///< particles touching the floor
  /// Contact history of touching pair (i, j), or nullptr when they do not touch.
  const ContactHistory* history(std::size_t i, std::size_t j) const;
};

/// Builds the pair list of all non-lofted particles closer than R_i + R_j + skin (except pairs
/// of two frozen particles), with
/// positions already wrapped into [0, Lx) x [0, Ly). Histories (and touching flags) of pairs
/// present in `old` are carried over; new pairs start with zero history. `mu_ref` sets the
/// pairs' PairScale (ContactConstants::mu_ref).
/// Throws std::invalid_argument when the box is narrower than 3 cells (2 R_max + skin each),
/// where the minimum-image search would be ambiguous.
void build_pair_list(const Particles& p, double Lx, double Ly, double skin, double mu_ref,
                     int threads, const PairList& old, PairList& out);

/// The narrowest periodic box (m, either side) build_pair_list accepts for grains up to r_max:
/// 3 neighbour cells of 2 r_max + skin. Callers that size a box check against it first.
double narrowest_periodic_box(double r_max, double skin);

/// The cached constants of pair (i, j), as build_pair_list and the bed reader set them.
PairList::Pair make_pair(const Particles& p, std::int32_t i, std::int32_t j, double sx,
                         double sy, double mu_ref);

}  // namespace tidesurf::dem
