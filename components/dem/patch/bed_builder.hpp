// Builds a settled bed of polydisperse spheres in the periodic patch box: radii from a
// truncated power law, random non-overlapping placement in a column, settling under a
// stepped-down gravity. Deterministic from the seed (own uniform-double mapping, not
// std::uniform_real_distribution, whose output is implementation-defined).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "components/dem/engine/dem_system.hpp"
#include "components/dem/patch/rubble_pile.hpp"

namespace tidesurf::dem {

/// poured: a random column settled under stepped-down gravity. carved: the seed's rubble pile,
/// a column carved from its centre and laid on the plane (rubble_pile.hpp).
enum class BedPreparation { poured, carved };
const char* to_string(BedPreparation p);
BedPreparation parse_bed_preparation(const std::string& name);  ///< throws naming the choices

struct BedSpec {
  BedPreparation preparation = BedPreparation::poured;
  RubblePileSpec pile;          ///< carved only
  std::size_t count = 7141;     ///< number of spheres (seed study)
  double r_min = 0.0596;        ///< m
  double r_max = 0.1786;        ///< m
  double size_slope = 3.0;      ///< cumulative N(>R) ~ R^-slope between r_min and r_max
  /// kg/m^3, target bulk density; the grain density is bulk_density / packing_fraction
  /// unless grain_density > 0.
  double bulk_density = 2200.0;
  /// Solid fraction assumed to convert bulk to grain density: about what this builder
  /// measures for the seed parameters (docs/dem.md); the report gives the measured value.
  double packing_fraction = 0.54;
  double grain_density = 0.0;   ///< kg/m^3; > 0 overrides the two above
  /// Solid fraction of the initial random column (random sequential placement jams near
  /// 0.38; lower means a taller column and a longer, faster fall).
  double column_fraction = 0.3;
  /// m/s^2, settling stages (magnitudes, pointing -z); the last is the real surface gravity.
  std::vector<double> stage_gravity = {1e-2, 1e-3, 1e-4};
  double stage_min_time = 2.0;   ///< s, minimum simulated time per stage
  double stage_max_time = 60.0;  ///< s, maximum simulated time per stage but the last
  /// s, maximum simulated time of the last stage (at the real surface gravity): a grain
  /// rolling off a single contact at 1e-4 m/s^2 takes minutes to stop. Of 12 reduced test
  /// beds (120 grains, 30 s stages) 5 still moved at the end; with a 150 s last stage, 2 (both
  /// still falling from the first stage). Only a bed still moving runs longer.
  double last_stage_max_time = 300.0;
  /// A stage ends when KE < rest_ke * M g R_min (total mass M, that stage's g): mean speed
  /// below sqrt(2 rest_ke g R_min), e.g. 3.5e-5 m/s at 1e-2 m/s^2 and 1e-6.
  double rest_ke = 1e-6;
  /// Overlap fraction allowed while settling (stiffness of the building stages only; the
  /// final stage uses the DemParams given to build_bed).
  double settle_overlap_fraction = 0.02;
  bool verbose = false;          ///< progress lines on stderr
};

struct BedReport {
  double grain_density = 0;      ///< kg/m^3
  double packing_fraction = 0;   ///< solid fraction of the bed interior (see docs/dem.md)
  double porosity = 0;           ///< 1 - packing_fraction
  double bulk_density = 0;       ///< kg/m^3, grain_density * packing_fraction
  double depth = 0;              ///< m, solid volume / (Lx Ly packing_fraction)
  double coordination = 0;       ///< mean particle-particle contacts per particle
  std::size_t contacts = 0;      ///< touching pairs
  std::size_t floor_contacts = 0;
  double kinetic_energy = 0;     ///< J, at the end
  double simulated_time = 0;     ///< s, all stages
  std::int64_t steps = 0;
  double column_height = 0;      ///< m, initial column
  std::string stages;            ///< one line per stage: g, time, KE
  /// KE at the end of the last stage over that stage's rest level (rest_ke M g R_min): <= 1
  /// when the bed came to rest, > 1 when the stage stopped at its time limit still moving.
  double rest_ratio = 0;
  bool at_rest() const { return rest_ratio <= 1.0; }
};

/// Radii (m) from the truncated power law, deterministic from `seed`.
std::vector<double> sample_radii(const BedSpec& spec, std::uint64_t seed);

/// Random non-overlapping centres for `radii` in [0,Lx) x [0,Ly) x [R, H - R] with H set by
/// spec.column_fraction (returned in *height). Deterministic from `seed`.
std::vector<Vec3> place_in_column(const std::vector<double>& radii, double Lx, double Ly,
                                  double column_fraction, std::uint64_t seed, double* height);

/// Called every 0.25 s of simulated settling with a line saying where the build is (stage,
/// simulated time, kinetic energy against the stage's rest level): a full-size bed takes
/// tens of minutes.
using BedProgressFn = std::function<void(const std::string& detail)>;

/// Where and how often build_bed saves its state (a full-size build takes 13-27 min): at the
/// end of every stage and, within a stage, every `minutes` of wall time (0: stage ends only).
/// A build that finds a checkpoint at `path` resumes from it and ends bit for bit as an
/// uninterrupted build would, so `path` must name the inputs (dem.patch puts the bed key in
/// it); the caller removes the files (`path`, `path` + ".stage") once the bed is saved.
struct BedCheckpoint {
  std::string path;      ///< empty: no checkpoints
  double minutes = 10.0;
};

/// Builds and settles the bed. The returned system carries `params` (its k_n and dt) and
/// the last stage's gravity; time is reset to 0 and displacements are measured from the end.
DemSystem build_bed(const DemParams& params, const BedSpec& spec, std::uint64_t seed,
                    BedReport* report = nullptr, const BedProgressFn& progress = {},
                    const BedCheckpoint& checkpoint = {});

/// Tiles a settled periodic bed nx x ny times laterally (box nx Lx x ny Ly): because the unit
/// bed is periodic, the copies join seamlessly. Positions, velocities and spins are copied;
/// contact histories are not (springs restart from zero, so run a short settle afterwards).
DemSystem tile_bed(const DemSystem& unit, int nx, int ny);

/// Measures packing, depth and coordination of a system (as in BedReport).
BedReport measure_bed(const DemSystem& s);

/// Volume (m^3) of the sphere of centre height c and radius r between the heights a and b.
double slab_volume(double c, double r, double a, double b);

}  // namespace tidesurf::dem
