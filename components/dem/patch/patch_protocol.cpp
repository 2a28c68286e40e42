#include "components/dem/patch/patch_protocol.hpp"

#include "components/surface/patch_frame.hpp"
#include "framework/digest.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include "framework/angles.hpp"
#include "framework/output_file.hpp"
#include "framework/run_lock.hpp"
#include "framework/test_hooks.hpp"

namespace tidesurf::dem {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

void add_params(Digest& d, const DemParams& p) {
  for (double v : {p.Lx, p.Ly, p.ceiling, p.eps_n, p.eps_t, p.mu_s, p.mu_r, p.mu_t, p.beta, p.expected_speed,
                   p.max_overlap_fraction, p.k_n, p.steps_per_collision, p.dt, p.skin})
    d.add_value(v);
  d.add_value(static_cast<std::uint64_t>(p.floor));
  d.add(to_string(p.contact_law));
  d.add_value(p.seed_damping_min);
  d.add("contact law " + std::to_string(kContactLawRevision));
}

// Acceleration during the tilt: magnitude |a0|, direction turning in the x-z plane from -z to
// a0's direction at a constant rate (the initial downslope direction is +x by construction).
Vec3 tilted(const Vec3& a0, double fraction) {
  const double mag = a0.norm();
  const double theta = patch_slope(a0) * std::clamp(fraction, 0.0, 1.0);
  const double phi = std::atan2(a0.y(), a0.x());
  return mag * Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), -std::cos(theta));
}

// The shortcuts change the result: they are part of every cache and checkpoint key.
void add_shortcuts(Digest& d, const PatchProtocol& P) {
  const QuiescentSkip& q = P.quiescent;
  for (double v : {q.wake_change, q.rest_speed, q.rest_acceleration, q.skip_displacement, q.scan_step, P.freeze_depth})
    d.add_value(v);
  d.add_value(static_cast<std::uint64_t>(q.check_interval));
  d.add(to_string(P.self_gravity.mode));
  d.add_value(static_cast<std::uint64_t>(P.quiescent_all_stages));
  if (P.active_set.enabled()) {  // keys without it stay as they were
    const ActiveSet& a = P.active_set;
    // "2": sleepers wake with their current force (1ccb802); beds tilted before are not reused.
    d.add("active set 2");
    for (double v : {a.sleep_speed, a.sleep_acceleration, a.wake_acceleration}) d.add_value(v);
    d.add_value(static_cast<std::uint64_t>(a.sleep_checks));
    d.add_value(static_cast<std::uint64_t>(a.check_interval));
  }
}

// What changes a tilted and settled bed besides the bed and the initial drive.
bool shapes_the_tilt(const PatchProtocol& P) {
  return (P.quiescent_all_stages && P.quiescent.wake_change > 0) || P.freeze_depth > 0 ||
         P.self_gravity.mode != SelfGravityMode::none || P.active_set.enabled();
}

}  // namespace

void write_moved_csv(const std::string& path, const std::vector<MovedRow>& rows) {
  std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    f << "t_s,moved_count,max_displacement_m,kinetic_energy_J,moving_count\n";
    char buf[160];
    for (const auto& r : rows) {
      std::snprintf(buf, sizeof buf, "%.10g,%ld,%.9g,%.9g,", r.t, r.moved, r.max_displacement, r.kinetic_energy);
      f << buf << (r.moving < 0 ? std::string("nan") : std::to_string(r.moving)) << '\n';
    }
    commit_stream(f, path);
  }
}

namespace {

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(field);
  return out;
}

bool parse_number(const std::string& s, double* v) {
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0';
}

}  // namespace

std::vector<MovedRow> read_moved_csv(const std::string& path) {
  std::vector<MovedRow> rows;
  std::ifstream f(path);
  std::string line;
  if (!std::getline(f, line)) return rows;
  // Column positions by name: files of every version (moving_count came later) read back.
  const auto header = split_commas(line);
  auto column = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int ct = column("t_s"), cm = column("moved_count"), cd = column("max_displacement_m"),
            ck = column("kinetic_energy_J"), cv = column("moving_count");
  if (ct < 0 || cm < 0 || cd < 0 || ck < 0) return rows;
  while (std::getline(f, line)) {
    const auto fields = split_commas(line);
    auto get = [&](int c, double* v) { return c >= 0 && c < static_cast<int>(fields.size()) && parse_number(fields[c], v); };
    double t, moved, dmax, ke, moving;
    if (!get(ct, &t) || !get(cm, &moved) || !get(cd, &dmax) || !get(ck, &ke)) continue;
    MovedRow r;
    r.t = t;
    r.moved = static_cast<long>(moved);
    r.max_displacement = dmax;
    r.kinetic_energy = ke;
    r.moving = get(cv, &moving) && std::isfinite(moving) ? static_cast<long>(moving) : -1;
    rows.push_back(r);
  }
  return rows;
}

std::vector<std::pair<std::string, double>> moving_summary(const std::vector<MovedRow>& rows) {
  const MovedRow* peak = nullptr;
  for (const auto& r : rows) {
    if (r.moving < 0) return {};
    if (!peak || r.moving > peak->moving) peak = &r;
  }
  if (!peak) return {};
  std::vector<std::pair<std::string, double>> out{{"peak_moving_count", static_cast<double>(peak->moving)}};
  if (peak->moving > 0) out.emplace_back("peak_moving_t_s", peak->t);
  return out;
}

MotionRecorder::MotionRecorder(const DemSystem& s, double threshold) : threshold_(threshold), last_(s.size()) {
  for (std::size_t i = 0; i < s.size(); ++i) last_[i] = s.displacement(i);
}

MovedRow MotionRecorder::record(const DemSystem& s) {
  MovedRow r;
  r.t = s.time();
  r.kinetic_energy = s.kinetic_energy();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3 d = s.displacement(i);
    const double limit = threshold_ * s.radius(i);
    r.max_displacement = std::max(r.max_displacement, d.norm());
    r.moved += d.norm() > limit;
    r.moving += (d - last_[i]).norm() > limit;
    last_[i] = d;
  }
  return r;
}

std::string bed_key(const PatchProtocol& p) {
  Digest d;
  add_params(d, p.params);
  const BedSpec& b = p.bed;
  d.add_value(static_cast<std::uint64_t>(b.count));
  for (double v : {b.r_min, b.r_max, b.size_slope, b.bulk_density, b.packing_fraction, b.grain_density,
                   b.column_fraction, b.stage_min_time, b.stage_max_time, b.last_stage_max_time, b.rest_ke,
                   b.settle_overlap_fraction})
    d.add_value(v);
  for (double g : b.stage_gravity) d.add_value(g);
  d.add_value(p.seed);
  if (b.preparation == BedPreparation::carved) {  // poured beds keep their earlier keys
    d.add(to_string(b.preparation));
    d.add_value(static_cast<std::uint64_t>(b.pile.count));
    for (double v : {b.pile.cloud_fraction, b.pile.G, b.pile.rest_ke, b.pile.min_free_fall_times,
                     b.pile.max_free_fall_times, b.pile.settle_max_time})
      d.add_value(v);
  }
  // Revision of build_bed's recipe: 2 = grains sorted in space (sort_spatially). Beds cached
  // by an earlier revision are other (valid) beds for the same inputs, so they get another key.
  d.add_value(std::uint64_t{2});
  return d.hex();
}

std::string ensure_bed(const PatchProtocol& P, const std::string& work_dir, BedReport* report,
                       const std::function<void(const std::string&)>& log, const BedProgressFn& progress) {
  const std::string dir = P.cache_dir.empty() ? work_dir : P.cache_dir;
  fs::create_directories(dir);
  const std::string key = bed_key(P);
  const std::string path = dir + "/bed_" + key + ".bed";
  if (fs::exists(path)) return path;
  // MPI ranks sharing the cache take turns: the second waits and loads the first one's bed
  // instead of building it again and writing over the same file.
  const CacheEntryLock lock(path + ".lock", [&] {
    if (log) log("another process is building the bed " + path + "; waiting for it");
  });
  if (fs::exists(path)) return path;
  // The build checkpoints in the patch's own work folder, at stage ends and every
  // checkpoint_minutes, and resumes from there.
  fs::create_directories(work_dir);
  const BedCheckpoint ckpt{work_dir + "/bed_" + key + ".ckpt", P.checkpoint_minutes};
  const bool resumed = fs::exists(ckpt.path);
  if (log)
    log(std::string(resumed ? "resuming the build of" : "building") + " a bed of " + std::to_string(P.bed.count) +
        " spheres (cached in " + path + ")");
  DemSystem b = build_bed(P.params, P.bed, P.seed, report, progress, ckpt);
  b.save(path);
  std::error_code ec;
  fs::remove(ckpt.path, ec);
  fs::remove(ckpt.path + ".stage", ec);
  return path;
}

std::string encounter_key(const PatchProtocol& P, const std::function<Vec3(double)>& encounter, double t0,
                          double t1) {
  const Vec3 a0 = encounter(t0);
  Digest ekey;
  ekey.add(bed_key(P));
  for (double v : {P.tilt_time, P.settle_time, P.record_interval, P.threshold, t0, t1, a0.x(), a0.y(), a0.z()}) ekey.add_value(v);
  add_shortcuts(ekey, P);
  for (int k = 1; k <= 16; ++k) {  // a fingerprint of the drive itself
    Vec3 a = encounter(t0 + (t1 - t0) * k / 16.0);
    ekey.add_value(a.x()), ekey.add_value(a.y()), ekey.add_value(a.z());
  }
  return ekey.hex();
}

// ---- run_patch's stages: prepare (the bed, or a resumed preparation), tilt, settle, encounter.
// A run starts from the furthest state it finds: the encounter's checkpoint, else the cached
// tilted and settled bed, else the bed (built or cached) through prepare, tilt and settle.
namespace {

/// What every stage of one run_patch uses: the protocol, the callbacks and the simulated time
/// of the whole protocol (the progress scale).
struct Stages {
  const PatchProtocol& P;
  const PatchCallbacks& cb;
  double total;  ///< s: tilt, settle and encounter

  void say(const std::string& s) const {
    if (cb.log) cb.log(s);
  }
  /// Advance `s` to t_end in chunks of 60 s of simulated time, calling `after_chunk` and
  /// reporting progress after each. Without the skip, advancing in chunks takes exactly the
  /// steps of one call (the step grid is the same), so cached tilted beds stay valid.
  void advance_reporting(DemSystem& s, double t_end, const char* stage,
                         const std::function<void(const DemSystem&)>& after_chunk) const {
    const double chunk = 60.0;
    while (s.time() < t_end - 1e-9 * s.dt()) {
      s.advance_to(std::min(t_end, s.time() + chunk));
      after_chunk(s);
      if (cb.progress) cb.progress(std::min(1.0, s.time() / total), stage);
    }
  }
};

/// The run's cached states and checkpoints, named by the keys of their inputs.
struct PatchFiles {
  std::string bed_key;
  std::string cache;        ///< the bed cache, or the work folder without one
  std::string enc_ckpt;     ///< the encounter's checkpoint and its rows, resumed only if the
  std::string enc_rows;     ///< encounter's inputs are unchanged
  std::string tilted_path;  ///< the tilted and settled bed (cached)
  std::string prep_ckpt;    ///< the tilt and settle's checkpoint (per patch, in the work folder)
};

PatchFiles patch_files(const PatchProtocol& P, const std::function<Vec3(double)>& encounter, const Vec3& a0,
                       double t0, double t1, const std::string& work_dir) {
  PatchFiles f;
  f.bed_key = bed_key(P);
  const std::string ekey = encounter_key(P, encounter, t0, t1);
  f.enc_ckpt = work_dir + "/encounter_" + ekey + ".ckpt";
  f.enc_rows = work_dir + "/encounter_" + ekey + ".rows.csv";

  // Tilted and settled bed: cached by the bed and the initial acceleration (rounded when
  // the reuse shortcut is on).
  Digest tkey;
  tkey.add(f.bed_key);
  tkey.add_value(P.tilt_time);
  tkey.add_value(P.settle_time);
  if (shapes_the_tilt(P)) add_shortcuts(tkey, P);  // keys without shortcuts stay as they were
  Vec3 key_a0 = a0;
  if (P.tilt_reuse_deg > 0) {
    double slope = rad_to_deg(patch_slope(a0));
    double q = deg_to_rad(std::round(slope / P.tilt_reuse_deg) * P.tilt_reuse_deg);
    double mag = std::exp(std::round(std::log(a0.norm()) / 0.01) * 0.01);  // 1 % magnitude bins
    key_a0 = mag * Vec3(std::sin(q), 0, -std::cos(q));
  }
  tkey.add_value(key_a0.x()), tkey.add_value(key_a0.y()), tkey.add_value(key_a0.z());
  f.cache = P.cache_dir.empty() ? work_dir : P.cache_dir;
  f.tilted_path = f.cache + "/tilted_" + tkey.hex() + ".bed";
  f.prep_ckpt = work_dir + "/prepare_" + tkey.hex() + ".ckpt";
  return f;
}

/// The encounter's checkpoint and the rows recorded up to it.
DemSystem resume_encounter(const PatchFiles& f, PatchRun& run) {
  run.notes += "resumed from " + f.enc_ckpt + "; ";
  run.rows = read_moved_csv(f.enc_rows);
  // The settled state is the tilted bed's (normally still in the cache).
  if (fs::exists(f.tilted_path)) run.settled_kinetic_energy = DemSystem::load(f.tilted_path).kinetic_energy();
  DemSystem s = DemSystem::load(f.enc_ckpt);
  // The rows are written before the state (run_encounter): a run killed between the two left
  // rows that run past the state's time. Those are dropped; the resumed run records them again.
  while (run.rows.size() > 1 && run.rows.back().t > s.time() + 0.5 * s.dt()) run.rows.pop_back();
  return s;
}

/// A tilted and settled bed from the cache (this patch's, or one of its tilt_reuse bin).
DemSystem reuse_tilted_bed(const PatchFiles& f, PatchRun& run) {
  run.notes += "reused tilted bed " + f.tilted_path + "; ";
  DemSystem s = DemSystem::load(f.tilted_path);
  run.settled_kinetic_energy = s.kinetic_energy();
  return s;
}

/// Saves the tilt and settle's state every checkpoint_minutes of wall time (after a chunk).
class PrepareCheckpoint {
 public:
  PrepareCheckpoint(const PatchProtocol& P, const std::string& path)
      : minutes_(P.checkpoint_minutes), path_(path), last_save_(Clock::now()) {}
  void operator()(const DemSystem& now) {
    const double minutes = std::chrono::duration<double>(Clock::now() - last_save_).count() / 60.0;
    if (minutes_ > 0 && minutes >= minutes_) {
      now.save(path_);
      test_kill_at_checkpoint("prepare");
      last_save_ = Clock::now();
    }
  }

 private:
  double minutes_;
  std::string path_;
  Clock::time_point last_save_;
};

/// Stage "prepare": the bed (built or from the cache), or the state of a preparation killed
/// in its tilt or settle; the shortcuts set, the substrate frozen and the clock at 0 for a
/// fresh one. `*resumed`: the state is a preparation checkpoint's.
DemSystem prepare(const Stages& st, const PatchFiles& f, const std::string& work_dir, PatchRun& run, bool* resumed) {
  const PatchProtocol& P = st.P;
  // The bed comes before the protocol's clock: its lines ride on the progress at 0 %.
  BedProgressFn bed_progress;
  if (st.cb.progress) bed_progress = [&st](const std::string& detail) { st.cb.progress(0.0, detail); };
  const std::string bed_path = ensure_bed(P, work_dir, &run.bed, st.cb.log, bed_progress);
  if (run.bed.steps > 0 && !run.bed.at_rest()) {
    char m[300];
    std::snprintf(m, sizeof m,
                  "warning: the bed did not come to rest (KE %.3g times the rest level when the last settling stage "
                  "reached its %.0f s limit); the tilt starts from a moving bed",
                  run.bed.rest_ratio, P.bed.last_stage_max_time);
    st.say(m);
    run.notes += std::string(m) + "; ";
  }
  // The tilt and settle of a full-size bed take hours: they checkpoint too (per patch, in
  // work_dir, so patches preparing the same tilted bed at once never share a file).
  *resumed = fs::exists(f.prep_ckpt);
  DemSystem s = DemSystem::load(bed_path);
  if (run.bed.depth == 0) run.bed = measure_bed(s);  // loaded from the cache: measure it again
  run.bed_kinetic_energy = s.kinetic_energy();
  if (*resumed) {
    s = DemSystem::load(f.prep_ckpt);
    run.notes += "resumed from " + f.prep_ckpt + "; ";
  }
  if (P.threads > 0) s.set_threads(P.threads);
  if (P.quiescent_all_stages) s.set_quiescent_skip(P.quiescent);  // neither is in the file
  s.set_self_gravity(P.self_gravity);
  s.set_active_set(P.active_set);  // the options are not in the file (the flags are)
  if (!*resumed) {
    if (P.freeze_depth > 0) {  // the frozen flags are in the checkpoint
      const std::size_t nf = s.freeze_below(run.bed.depth - P.freeze_depth);
      st.say("frozen substrate: " + std::to_string(nf) + " of " + std::to_string(s.size()) +
             " grains deeper than " + std::to_string(P.freeze_depth) + " m below the surface");
    }
    s.reset_clock(0.0);
  }
  return s;
}

/// Stage "tilt": g turns from the bed normal to the facet's initial acceleration a0 over
/// tilt_time (what a resumed preparation has not done yet).
void tilt(const Stages& st, DemSystem& s, const Vec3& a0, bool resumed, PrepareCheckpoint& checkpoint) {
  const double T = st.P.tilt_time;
  if (s.time() < T - 1e-9 * s.dt()) {
    s.set_acceleration([a0, T](double t) { return T > 0 ? tilted(a0, t / T) : a0; });
    char m[200];
    std::snprintf(m, sizeof m, "tilting to %.2f deg over %.3g h (k_n = %.4g N/m, dt = %.3g s: %.3g steps)%s",
                  rad_to_deg(patch_slope(a0)),
                  T / 3600.0, s.k_n(), s.dt(), T / s.dt(), resumed ? ", resumed" : "");
    st.say(m);
    st.advance_reporting(s, T, "tilt", std::ref(checkpoint));
  }
}

/// Stage "settle": settle_time under the constant a0, after the tilt.
void settle(const Stages& st, DemSystem& s, const Vec3& a0, PrepareCheckpoint& checkpoint) {
  s.set_acceleration([a0](double) { return a0; });
  {
    char m[64];
    std::snprintf(m, sizeof m, "settling for %.3g h", st.P.settle_time / 3600.0);
    st.say(m);
  }
  st.advance_reporting(s, st.P.tilt_time + st.P.settle_time, "settle", std::ref(checkpoint));
}

/// The state the encounter starts from (or resumes at); `*steps_found`: the steps already in
/// it. A fresh preparation is cached as the tilted bed, and its checkpoint removed.
DemSystem encounter_start(const Stages& st, const PatchFiles& f, const Vec3& a0, const std::string& work_dir,
                          PatchRun& run, std::int64_t* steps_found) {
  if (fs::exists(f.enc_ckpt) && fs::exists(f.enc_rows)) {
    DemSystem s = resume_encounter(f, run);
    *steps_found = s.steps_taken();
    return s;
  }
  if (fs::exists(f.tilted_path)) {
    DemSystem s = reuse_tilted_bed(f, run);
    *steps_found = s.steps_taken();
    return s;
  }
  bool resumed = false;
  DemSystem s = prepare(st, f, work_dir, run, &resumed);
  *steps_found = s.steps_taken();
  PrepareCheckpoint checkpoint(st.P, f.prep_ckpt);
  tilt(st, s, a0, resumed, checkpoint);
  settle(st, s, a0, checkpoint);
  run.settled_kinetic_energy = s.kinetic_energy();
  s.save(f.tilted_path);
  std::error_code ec;
  fs::remove(f.prep_ckpt, ec);  // the tilted bed replaces it
  return s;
}

/// Stage "encounter": the drive from t0 to t1, a row of moved.csv every record_interval (and a
/// snapshot), the rows and the state checkpointed every checkpoint_minutes; then the end
/// state into `run` and the checkpoint removed.
void run_encounter(const Stages& st, DemSystem& sys, const std::function<Vec3(double)>& encounter, double t0,
                   double t1, const PatchFiles& f, PatchRun& run) {
  const PatchProtocol& P = st.P;
  const PatchCallbacks& cb = st.cb;
  if (P.threads > 0) sys.set_threads(P.threads);
  sys.set_quiescent_skip(P.quiescent);
  sys.set_self_gravity(P.self_gravity);
  sys.set_active_set(P.active_set);
  const bool fresh = run.rows.empty();
  if (fresh) {
    // Fresh encounter: the clock is the tape's, displacements count from here.
    sys.reset_clock(t0);
    sys.mark_reference();
  }
  // The state here is the previous record: the encounter start, or the resumed checkpoint
  // (saved at a record time), so a resumed run counts the same grains moving.
  MotionRecorder recorder(sys, P.threshold);
  if (fresh) run.rows.push_back(recorder.record(sys));
  sys.set_acceleration(encounter);
  // Record times are fixed from t0, so a resumed run records at the same times.
  auto last_save = Clock::now();
  std::vector<Vec3> start(sys.size());
  for (std::size_t i = 0; i < sys.size(); ++i) start[i] = sys.unwrapped_position(i) - sys.displacement(i);
  while (sys.time() < t1 - 1e-9 * std::max(1.0, std::fabs(t1))) {
    double next = std::min(t1, t0 + (std::floor((sys.time() - t0) / P.record_interval + 1e-9) + 1) * P.record_interval);
    sys.advance_to(next);
    run.rows.push_back(recorder.record(sys));
    if (cb.snapshot) cb.snapshot(sys.time(), sys, start);
    if (cb.progress) cb.progress((P.tilt_time + P.settle_time + sys.time() - t0) / st.total, "encounter");
    double minutes = std::chrono::duration<double>(Clock::now() - last_save).count() / 60.0;
    if (P.checkpoint_minutes > 0 && minutes >= P.checkpoint_minutes) {
      // Rows first, then the state (each file atomic): wherever a kill lands, a checkpoint
      // that exists has rows up to its time at least. The other order could leave a state
      // whose rows stop one record short (a gap in moved.csv after the resume), or, at the
      // first checkpoint, a state without rows, which a rerun would ignore.
      write_moved_csv(f.enc_rows, run.rows);
      sys.save(f.enc_ckpt);
      test_kill_at_checkpoint("encounter");
      last_save = Clock::now();
    }
  }
  run.radius.resize(sys.size());
  run.start_position = start;
  run.displacement.resize(sys.size());
  for (std::size_t i = 0; i < sys.size(); ++i) {
    run.radius[i] = sys.radius(i);
    run.displacement[i] = sys.displacement(i);
  }
  // The encounter is done: its checkpoint is no longer needed.
  std::error_code ec;
  fs::remove(f.enc_ckpt, ec);
  fs::remove(f.enc_rows, ec);
}

}  // namespace

std::function<void(double, const std::string&)> progress_every(double percent, const std::string& name,
                                                                const std::function<void(const std::string&)>& log) {
  struct State {
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    int reported = -1;
    double first_fraction = -1;
  };
  auto st = std::make_shared<State>();
  const double per = std::max(percent, 0.1) / 100.0;
  return [st, name, log, per](double fraction, const std::string& stage) {
    const int step = static_cast<int>(fraction / per);
    if (st->first_fraction < 0) st->first_fraction = fraction, st->reported = step;  // the start: no line
    if (step <= st->reported || fraction <= st->first_fraction) return;
    st->reported = step;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - st->start).count();
    const double left = wall / (fraction - st->first_fraction) * (1.0 - fraction);
    char line[200];
    std::snprintf(line, sizeof line, "%s: %.0f %% (%s), %.1f min, ~%.0f min left", name.c_str(), 100.0 * fraction,
                  stage.c_str(), wall / 60.0, std::max(0.0, left / 60.0));
    log(line);
  };
}

PatchRun run_patch(const PatchProtocol& P, const std::function<Vec3(double)>& encounter, double t0, double t1,
                   const std::string& work_dir, const PatchCallbacks& cb) {
  fs::create_directories(work_dir);
  if (!P.cache_dir.empty()) fs::create_directories(P.cache_dir);
  PatchRun run;
  const Vec3 a0 = encounter(t0);
  const Stages st{P, cb, P.tilt_time + P.settle_time + (t1 - t0)};
  const PatchFiles files = patch_files(P, encounter, a0, t0, t1, work_dir);

  std::int64_t steps_found = 0;  // steps already in the state this call starts from
  DemSystem sys = encounter_start(st, files, a0, work_dir, run, &steps_found);
  // A run that reused a tilted bed or resumed still reports the bed it stands on.
  const std::string bed_file = files.cache + "/bed_" + files.bed_key + ".bed";
  if (run.bed.depth == 0 && fs::exists(bed_file)) {
    const DemSystem bed = DemSystem::load(bed_file);
    run.bed = measure_bed(bed);
    run.bed_kinetic_energy = bed.kinetic_energy();
  }
  run_encounter(st, sys, encounter, t0, t1, files, run);

  run.lofted = sys.particles().lofted_count();
  run.steps = sys.steps_taken();
  run.steps_this_run = sys.steps_taken() - steps_found;
  run.dt = sys.dt();
  run.k_n = sys.k_n();
  run.skipped_time = sys.quiescent_skip().skipped_time;
  run.slept_grain_steps = sys.active_set().slept_grain_steps;
  run.simulated_time = st.total;
  run.frozen = sys.particles().frozen_count();
  return run;
}

}  // namespace tidesurf::dem
