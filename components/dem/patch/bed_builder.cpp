#include "components/dem/patch/bed_builder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "components/dem/engine/neighbor_list.hpp"
#include "framework/json.hpp"

namespace tidesurf::dem {

namespace {
/// Uniform double in [0, 1) from the top 53 bits: the same on every platform.
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double sphere_volume(double r) { return 4.0 / 3.0 * constants::pi * r * r * r; }

}  // namespace

double slab_volume(double c, double r, double a, double b) {
  const double lo = std::max(a - c, -r), hi = std::min(b - c, r);
  if (hi <= lo) return 0.0;
  auto F = [r](double u) { return constants::pi * (r * r * u - u * u * u / 3.0); };
  return F(hi) - F(lo);
}

std::vector<double> sample_radii(const BedSpec& spec, std::uint64_t seed) {
  auto refuse = [](const char* field, double value, const char* valid) {
    char v[32];
    std::snprintf(v, sizeof v, "%g", value);
    throw DemParamError(field, std::string("BedSpec.") + field + " = " + v + " is invalid: must be " + valid);
  };
  if (spec.count == 0) refuse("count", 0.0, "> 0");
  if (!(spec.r_min > 0)) refuse("r_min", spec.r_min, "> 0 (m)");
  if (!(spec.r_max >= spec.r_min)) refuse("r_max", spec.r_max, ">= r_min (m)");
  if (!(spec.size_slope > 0)) refuse("size_slope", spec.size_slope, "> 0");
  std::mt19937_64 rng(seed);
  // Inverse CDF of N(>R) ~ R^-q truncated to [r_min, r_max]:
  // P(>R) = (R^-q - r_max^-q) / (r_min^-q - r_max^-q).
  const double q = spec.size_slope;
  const double a = std::pow(spec.r_min, -q), b = std::pow(spec.r_max, -q);
  std::vector<double> r(spec.count);
  for (auto& x : r) {
    const double u = uniform(rng);
    x = std::pow(b + u * (a - b), -1.0 / q);
    x = std::min(spec.r_max, std::max(spec.r_min, x));
  }
  return r;
}

std::vector<Vec3> place_in_column(const std::vector<double>& radii, double Lx, double Ly,
                                  double column_fraction, std::uint64_t seed, double* height) {
  double vol = 0, rmax = 0;
  for (double r : radii) {
    vol += sphere_volume(r);
    rmax = std::max(rmax, r);
  }
  double H = vol / (Lx * Ly * column_fraction) + 2.0 * rmax;
  // Placement hash grid, cells of 2 r_max: candidates are in the 27 surrounding cells.
  const double cell = 2.0 * rmax;
  const int nx = std::max(1, static_cast<int>(Lx / cell)), ny = std::max(1, static_cast<int>(Ly / cell));
  std::mt19937_64 rng(seed ^ 0x9E3779B97F4A7C15ULL);
  for (int attempt = 0; attempt < 20; ++attempt, H *= 1.15) {
    const int nz = static_cast<int>(H / cell) + 1;
    std::vector<std::vector<int>> grid(static_cast<std::size_t>(nx) * ny * nz);
    std::vector<Vec3> pos(radii.size());
    bool ok = true;
    for (std::size_t k = 0; k < radii.size() && ok; ++k) {
      const double r = radii[k];
      bool placed = false;
      for (int tries = 0; tries < 2000 && !placed; ++tries) {
        const Vec3 c(uniform(rng) * Lx, uniform(rng) * Ly, r + uniform(rng) * (H - 2 * r));
        const int cx = std::min(nx - 1, static_cast<int>(c.x() / Lx * nx));
        const int cy = std::min(ny - 1, static_cast<int>(c.y() / Ly * ny));
        const int cz = std::min(nz - 1, static_cast<int>(c.z() / cell));
        bool clear = true;
        for (int dz = -1; dz <= 1 && clear; ++dz) {
          const int kz = cz + dz;
          if (kz < 0 || kz >= nz) continue;
          for (int dy = -1; dy <= 1 && clear; ++dy)
            for (int dx = -1; dx <= 1 && clear; ++dx) {
              const int kx = ((cx + dx) % nx + nx) % nx, ky = ((cy + dy) % ny + ny) % ny;
              for (int j : grid[(static_cast<std::size_t>(kz) * ny + ky) * nx + kx]) {
                Vec3 d = pos[j] - c;
                d.x() -= Lx * std::round(d.x() / Lx);
                d.y() -= Ly * std::round(d.y() / Ly);
                if (d.squaredNorm() < (r + radii[j]) * (r + radii[j])) {
                  clear = false;
                  break;
                }
              }
            }
        }
        if (clear) {
          pos[k] = c;
          grid[(static_cast<std::size_t>(cz) * ny + cy) * nx + cx].push_back(static_cast<int>(k));
          placed = true;
        }
      }
      ok = placed;
    }
    if (ok) {
      if (height) *height = H;
      return pos;
    }
  }
  throw std::runtime_error("place_in_column: could not place the spheres without overlap; "
                           "lower column_fraction");
}

DemSystem tile_bed(const DemSystem& unit, int nx, int ny) {
  if (nx < 1 || ny < 1)
    throw std::invalid_argument("tile_bed: nx = " + std::to_string(nx) + ", ny = " +
                                std::to_string(ny) + " must be >= 1");
  DemParams p = unit.params();
  const double Lx = p.Lx, Ly = p.Ly;
  p.Lx *= nx;
  p.Ly *= ny;
  // Keep the unit's contact constants (the overlap rule would give the same k_n and dt for
  // the same radii range, but explicit values make that certain).
  p.k_n = unit.k_n();
  p.dt = unit.dt();
  const Particles& u = unit.particles();
  std::vector<double> radii;
  std::vector<Vec3> pos;
  for (int a = 0; a < nx; ++a)
    for (int b = 0; b < ny; ++b)
      for (std::size_t k = 0; k < unit.size(); ++k) {
        radii.push_back(u.radius[k]);
        // Wrapped copy of the unit position (between rebuilds x may lie up to skin/2 out).
        const double x = u.x[k] - Lx * std::floor(u.x[k] / Lx);
        const double y = u.y[k] - Ly * std::floor(u.y[k] / Ly);
        pos.emplace_back(x + a * Lx, y + b * Ly, u.z[k]);
      }
  const double rho = u.mass[0] / sphere_volume(u.radius[0]);
  DemSystem s(p, radii, pos, rho, unit.time());
  std::size_t i = 0;
  for (int a = 0; a < nx; ++a)
    for (int b = 0; b < ny; ++b)
      for (std::size_t k = 0; k < unit.size(); ++k, ++i) {
        s.set_velocity(i, unit.velocity(k));
        s.set_spin(i, unit.spin(k));
      }
  return s;
}

BedReport measure_bed(const DemSystem& s) {
  const Particles& p = s.particles();
  const double A = s.params().Lx * s.params().Ly;
  double vol = 0, rmax = 0, mass = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.lofted[k]) continue;
    vol += sphere_volume(p.radius[k]);
    mass += p.mass[k];
    rmax = std::max(rmax, p.radius[k]);
  }
  BedReport r;
  r.grain_density = mass / vol;
  // Packing of the interior, away from the floor's wall ordering and the rough surface:
  // slab [R_max, h - R_max] with h = V / (A phi), iterated to consistency.
  double phi = 0.6, h = vol / (A * phi);
  for (int it = 0; it < 20; ++it) {
    double a = rmax, b = h - rmax;
    if (b - a < 0.02) {  // too shallow for a clean interior: use the whole depth
      a = 0;
      b = h;
    }
    double v = 0;
    for (std::size_t k = 0; k < p.size(); ++k)
      if (!p.lofted[k]) v += slab_volume(p.z[k], p.radius[k], a, b);
    phi = v / (A * (b - a));
    h = vol / (A * phi);
  }
  r.packing_fraction = phi;
  r.porosity = 1.0 - phi;
  r.bulk_density = r.grain_density * phi;
  r.depth = h;
  r.contacts = s.contacts().touching_count();
  r.floor_contacts = s.contacts().floor_count();
  r.coordination = 2.0 * static_cast<double>(r.contacts) / static_cast<double>(p.size());
  r.kinetic_energy = s.kinetic_energy();
  return r;
}

namespace {
/// The builder's own state beside a checkpointed DemSystem: the stage to continue, its start
/// time, and what the report has gathered so far. Doubles in hex (%a) so a resume is exact.
struct BuildState {
  std::size_t stage = 0;
  double stage_start = 0, simulated = 0, column_height = 0, last_rest_ratio = 0;
  std::int64_t steps0 = 0, system_steps = 0;  ///< system_steps ties it to its DemSystem file
  std::string log;
};

void save_build_state(const std::string& path, const BuildState& b) {
  char line[512];
  std::snprintf(line, sizeof line, "tidesurf-bed-build 1\n%zu %a %a %a %a %lld %lld\n", b.stage, b.stage_start,
                b.simulated, b.column_height, b.last_rest_ratio, static_cast<long long>(b.steps0),
                static_cast<long long>(b.system_steps));
  write_file_atomic(path, line + b.log);
}

/// False when there is no usable state (missing, another version, or not the one that goes
/// with the saved system: a kill between the two renames).
bool load_build_state(const std::string& path, BuildState* b) {
  std::ifstream f(path);
  std::string magic, version, numbers;
  if (!(f >> magic >> version) || magic != "tidesurf-bed-build" || version != "1") return false;
  std::getline(f, numbers);
  std::getline(f, numbers);
  long long s0 = 0, ss = 0;
  if (std::sscanf(numbers.c_str(), "%zu %la %la %la %la %lld %lld", &b->stage, &b->stage_start, &b->simulated,
                  &b->column_height, &b->last_rest_ratio, &s0, &ss) != 7)
    return false;
  b->steps0 = s0;
  b->system_steps = ss;
  std::ostringstream rest;
  rest << f.rdbuf();
  b->log = rest.str();
  return true;
}
}  // namespace

const char* to_string(BedPreparation p) { return p == BedPreparation::carved ? "carved" : "poured"; }

BedPreparation parse_bed_preparation(const std::string& name) {
  if (name == "poured") return BedPreparation::poured;
  if (name == "carved") return BedPreparation::carved;
  throw std::invalid_argument("bed preparation '" + name + "' is unknown: use poured or carved");
}

namespace {
/// The seed's preparation: a rubble pile (cached beside the checkpoint), a column carved from
/// its centre (k x k copies of a column of side L/k when one of side L does not fit inside
/// the pile), laid on the plane and settled at the last stage's gravity.
DemSystem build_carved_bed(const DemParams& params, const BedSpec& spec, std::uint64_t seed, BedReport* report,
                           const BedProgressFn& progress, const BedCheckpoint& checkpoint) {
  if (params.Lx != params.Ly) throw std::invalid_argument("carved beds need a square box (Lx = Ly)");
  const double rho = spec.grain_density > 0 ? spec.grain_density : spec.bulk_density / spec.packing_fraction;
  const std::string pile_path = checkpoint.path.empty() ? "" : checkpoint.path + ".pile";
  PileReport pile_report;
  DemSystem pile = [&]() {
    if (!pile_path.empty() && std::filesystem::exists(pile_path)) return DemSystem::load(pile_path);
    const RadiusSampler sample = [&](std::size_t n) {
      BedSpec s = spec;
      s.count = n;
      return sample_radii(s, seed);
    };
    DemSystem p = build_rubble_pile(params, sample, rho, spec.pile, seed, &pile_report, progress);
    if (!pile_path.empty()) p.save(pile_path);
    return p;
  }();
  std::ostringstream log;
  if (pile_report.grains)
    log << "rubble pile: " << pile_report.grains << " grains, radius " << pile_report.radius << " m, packing "
        << pile_report.packing_fraction << " inside half the radius, surface gravity " << pile_report.surface_gravity
        << " m/s^2, " << pile_report.simulated_time << " s (" << pile_report.simulated_time / pile_report.free_fall_time
        << " free-fall times), KE " << pile_report.rest_ratio << "x the rest level, G " << spec.pile.G
        << ", largest overlap " << pile_report.max_overlap << " R\n";
  else
    log << "rubble pile: " << pile.size() << " grains, from " << pile_path << "\n";
  CarvedPatch carved;
  int k = 1;
  // A tile is a periodic box too.
  const double narrowest_tile = narrowest_periodic_box(spec.r_max, params.skin);
  for (;; ++k) {
    const std::size_t per_tile = static_cast<std::size_t>(std::llround(static_cast<double>(spec.count) / (k * k)));
    try {
      carved = carve_patch(pile, params.Lx / k, per_tile);
      break;
    } catch (const std::invalid_argument& e) {
      if (k >= 6 || params.Lx / (k + 1) < narrowest_tile) {
        std::ostringstream m;
        m << "carved bed: the " << params.Lx / k << " m column does not fit inside the " << pile.size()
          << "-grain pile (" << e.what() << "), and a narrower one would be below " << narrowest_tile
          << " m (3 neighbour cells of 2 R_max + skin): raise pile_grains";
        throw std::invalid_argument(m.str());
      }
    }
  }
  log << "carved: " << k << " x " << k << " copies of a " << params.Lx / k << " m column " << carved.depth
      << " m high (" << carved.radii.size() << " grains each, " << carved.dropped
      << " dropped at the periodic sides)\n";
  DemParams unit_params = params;
  unit_params.Lx = unit_params.Ly = params.Lx / k;
  unit_params.floor = true;
  DemSystem unit(unit_params, carved.radii, carved.positions, rho);
  DemSystem s = k > 1 ? tile_bed(unit, k, k) : std::move(unit);
  s.sort_spatially();
  const double g = spec.stage_gravity.back();
  s.set_acceleration([g](double) { return Vec3(0, 0, -g); });
  double total_mass = 0;
  for (std::size_t i = 0; i < s.size(); ++i) total_mass += s.mass(i);
  const double ke_rest = spec.rest_ke * total_mass * g * s.constants().r_min;
  const double t0 = s.time();
  double ke = 0;
  while (true) {
    s.advance_to(s.time() + 0.25);
    ke = s.kinetic_energy();
    const double t = s.time() - t0;
    if (progress) {
      std::ostringstream m;
      m.precision(3);
      m << "settling the carved bed on the plane: " << t << " s of at most " << spec.pile.settle_max_time << " s, KE "
        << ke / ke_rest << "x the rest level";
      progress(m.str());
    }
    if ((t >= spec.stage_min_time && ke < ke_rest) || t >= spec.pile.settle_max_time) break;
  }
  const double settle_time = s.time() - t0;
  log << "settled on the plane: g = " << g << " m/s^2, " << settle_time << " s, KE " << ke / ke_rest
      << "x the rest level" << (ke < ke_rest ? "" : ", NOT at rest: the time limit reached") << "\n";
  s.sort_spatially();
  s.reset_clock(0.0);
  s.mark_reference();
  if (report) {
    *report = measure_bed(s);
    report->simulated_time = pile_report.simulated_time + settle_time;
    report->steps = pile_report.steps + s.steps_taken();
    report->stages = log.str();
    report->rest_ratio = ke / ke_rest;
  }
  return s;
}
}  // namespace

DemSystem build_bed(const DemParams& params, const BedSpec& spec, std::uint64_t seed,
                    BedReport* report, const BedProgressFn& progress, const BedCheckpoint& checkpoint) {
  validate(params);
  if (spec.preparation == BedPreparation::carved)
    return build_carved_bed(params, spec, seed, report, progress, checkpoint);
  if (spec.stage_gravity.empty())
    throw std::invalid_argument("BedSpec.stage_gravity: need at least one stage");
  const std::vector<double> radii = sample_radii(spec, seed);
  const double rho = spec.grain_density > 0 ? spec.grain_density
                                            : spec.bulk_density / spec.packing_fraction;
  BuildState resume;
  bool resuming = !checkpoint.path.empty() && std::filesystem::exists(checkpoint.path) &&
                        load_build_state(checkpoint.path + ".stage", &resume);
  DemSystem s = [&]() {
    if (resuming) {
      DemSystem c = DemSystem::load(checkpoint.path);
      if (c.steps_taken() == resume.system_steps) return c;
      resume = BuildState{};  // killed between the two files: start again
      resuming = false;
    }
    double H = 0;
    const std::vector<Vec3> pos =
        place_in_column(radii, params.Lx, params.Ly, spec.column_fraction, seed, &H);
    resume.column_height = H;
    // Building stages: stiff enough for the fall from the column top at the first stage's g.
    DemParams build = params;
    build.contact_law = ContactLaw::constant_stiffness;  // the seed table's is too soft for it
    build.k_n = 0;
    build.dt = 0;
    build.expected_speed =
        std::max(params.expected_speed, std::sqrt(2.0 * spec.stage_gravity.front() * H));
    build.max_overlap_fraction = spec.settle_overlap_fraction;
    DemSystem fresh(build, radii, pos, rho);
    // Poured grains are in random order in memory; sorted in space, a grain's partners are
    // near it in the arrays too (cheaper steps while settling, and again once settled below).
    fresh.sort_spatially();
    resume.steps0 = fresh.steps_taken();
    resume.stage_start = fresh.time();
    return fresh;
  }();
  const double H = resume.column_height;
  // The final stiffness (what the caller asked for), applied once the fall is over.
  const ContactConstants fin = derive_constants(params, s.constants().r_min,
                                                s.constants().r_max, s.constants().m_min,
                                                s.constants().m_max);
  double total_mass = 0;
  for (std::size_t k = 0; k < s.size(); ++k) total_mass += s.mass(k);

  std::ostringstream log;
  log << resume.log;
  double sim = resume.simulated;
  const std::int64_t steps0 = resume.steps0;
  double last_rest_ratio = resume.last_rest_ratio;
  auto last_save = std::chrono::steady_clock::now();
  auto save = [&](std::size_t stage, double stage_start) {
    BuildState b{stage, stage_start, sim, H, last_rest_ratio, steps0, s.steps_taken(), log.str()};
    save_build_state(checkpoint.path + ".stage", b);  // first: a state newer than its system is discarded
    s.save(checkpoint.path);
    last_save = std::chrono::steady_clock::now();
  };
  for (std::size_t st = resume.stage; st < spec.stage_gravity.size(); ++st) {
    const double g = spec.stage_gravity[st];
    const bool continuing = resuming && st == resume.stage && s.time() > resume.stage_start;
    // After the first (falling) stage the bed is nearly static: switch to the final, softer
    // contacts (if softer) so the remaining stages take the caller's, longer dt.
    const bool other_law = fin.mu_ref != s.constants().mu_ref;
    if (st == 1 && !continuing && (other_law || fin.k_n < s.k_n())) s.set_contact(fin);
    s.set_acceleration([g](double) { return Vec3(0, 0, -g); });
    const double t0 = continuing ? resume.stage_start : s.time();
    const double max_time = st + 1 == spec.stage_gravity.size() ? spec.last_stage_max_time : spec.stage_max_time;
    const double ke_rest = spec.rest_ke * total_mass * g * s.constants().r_min;
    double ke = 0;
    while (true) {
      s.advance_to(s.time() + 0.25);
      ke = s.kinetic_energy();
      const double dt_stage = s.time() - t0;
      if (spec.verbose)
        std::cerr << "build_bed: stage " << st << " g = " << g << " t = " << dt_stage
                  << " s KE = " << ke << " J (rest < " << ke_rest << ")\n";
      if (progress) {
        std::ostringstream m;
        m.precision(3);
        m << "building the bed: stage " << st + 1 << " of " << spec.stage_gravity.size()
          << " (g = " << g << " m/s^2), " << dt_stage << " s of at most " << max_time
          << " s, KE " << ke / ke_rest << "x the rest level";
        progress(m.str());
      }
      if (dt_stage >= spec.stage_min_time && ke < ke_rest) break;
      if (dt_stage >= max_time) break;
      if (!checkpoint.path.empty() && checkpoint.minutes > 0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - last_save).count() >=
              60.0 * checkpoint.minutes)
        save(st, t0);
    }
    last_rest_ratio = ke / ke_rest;
    log << "stage " << st << ": g = " << g << " m/s^2, " << s.time() - t0 << " s, KE = " << ke
        << " J (" << last_rest_ratio << "x the rest level" << (ke < ke_rest ? "" : ", NOT at rest: the stage time limit reached")
        << "), k_n = " << s.k_n() << " N/m, dt = " << s.dt() << " s\n";
    sim += s.time() - t0;
    if (!checkpoint.path.empty() && st + 1 < spec.stage_gravity.size()) save(st + 1, s.time());
  }
  if (s.k_n() != fin.k_n || s.dt() != fin.dt || s.constants().mu_ref != fin.mu_ref) s.set_contact(fin);
  const std::int64_t steps = s.steps_taken() - steps0;
  s.sort_spatially();  // grains moved while settling: renumber them once more for the runs
  s.reset_clock(0.0);
  s.mark_reference();
  if (report) {
    *report = measure_bed(s);
    report->simulated_time = sim;
    report->steps = steps;
    report->column_height = H;
    report->stages = log.str();
    report->rest_ratio = last_rest_ratio;
  }
  return s;
}

}  // namespace tidesurf::dem
