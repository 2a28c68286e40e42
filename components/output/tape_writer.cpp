#include "components/output/tape_writer.hpp"

#include <cmath>
#include <cstdio>

#include "framework/json.hpp"
#include "framework/registry.hpp"
#include "framework/time_scales.hpp"

namespace tidesurf {

namespace {
const char* kFrameText =
    "per facet, fixed over the window, body-frame unit vectors: z = outward unit normal; x = initial downslope "
    "direction = tangential part of a_net at the window start (a_net - (a_net.n) n, normalised; on a flat facet, "
    "where it is below 1e-12 |a_net|, the body axis least aligned with n projected on the facet plane); y = z x x";
Json vec_json(const Vec3& v) { return Json(std::vector<double>{v.x(), v.y(), v.z()}); }
Json quat_json(const Quat& q) { return Json(std::vector<double>{q.w(), q.x(), q.y(), q.z()}); }
}  // namespace

ComponentInfo TapeOutput::info() {
  ComponentInfo i;
  i.type = "output.tape";
  i.summary = "Writes each facet's net acceleration in its patch frame at every sync time to DIR/tape.bin (+ tape.json).";
  i.description =
      "The tape the DEM patches read (Tape::read in components/surface/tape_format.hpp, which documents the "
      "versioned binary format: little-endian float64, header with counts and CRC-32 checksums, patch frames, then "
      "one record per sync time). Patch frame: z = outward normal, x = initial downslope direction (the tangential "
      "part of a_net at the window start), y = z x x. tape.json holds the metadata: format version, scenario, body "
      "source, facet and sample counts, times, frame definition, and the orientation (attitude at the start and at "
      "t = 0, Earth's direction in the body frame at t = 0) when body.attitude and earth.position are available.";
  i.parameters.string("file", "tape.bin", "Tape file name inside the run folder (metadata: same name, .json).");
  i.inputs = {
      Port::reads(channels::surface_acceleration),
      Port::reads(channels::body_model, "facet normals"),
      Port::reads_optional(channels::body_attitude, "orientation metadata"),
      Port::reads_optional(channels::earth_position, "orientation metadata (Earth's direction in the body frame)"),
  };
  i.is_output = true;
  return i;
}

TapeOutput::TapeOutput(const Parameters& params, const RunContext& ctx) : Component(params, ctx) {
  const std::string& f = params.string("file");
  if (f.empty() || f.find('/') != std::string::npos)
    params.fail("file", "give a plain file name (it is written inside the run folder), e.g. tape.bin");
}

std::vector<std::string> TapeOutput::output_files() const {
  const std::string& f = params_.string("file");
  const auto dot = f.rfind('.');
  return {f, (dot == std::string::npos ? f : f.substr(0, dot)) + ".json"};
}

void TapeOutput::connect(Bus& bus) {
  body_ = bus.input(channel(channels::body_model), name());
  accel_ = bus.input(channel(channels::surface_acceleration), name());
  attitude_ = bus.input(channel(channels::body_attitude), name());
  earth_ = bus.input(channel(channels::earth_position), name());
  body_source_ = bus.channel(channel(channels::body_model).name).origin;
  const std::string& f = params_.string("file");
  path_ = ctx_.out_dir + "/" + f;
  const auto dot = f.rfind('.');
  json_path_ = ctx_.out_dir + "/" + (dot == std::string::npos ? f : f.substr(0, dot)) + ".json";
}

void TapeOutput::initialize(double t0) {
  const BodyModelPtr body = body_.value();
  const FacetField<Vec3> a = accel_.at(t0);
  if (!body || a.size() != body->facet_count())
    throw RunError(name() + ": surface.acceleration has " + std::to_string(a.size()) + " facets, body.model " +
                   std::to_string(body ? body->facet_count() : 0));
  frames_.resize(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec3& n = body->normals[i];
    frames_[i] = patch_frame(n, a[i]);
    const Vec3 tan = a[i] - a[i].dot(n) * n;
    if (!(tan.norm() > 1e-12 * a[i].norm())) ++flat_facets_;
  }
  try {
    writer_ = std::make_unique<TapeWriter>(path_, frames_);
  } catch (const TapeError& e) {
    throw RunError(name() + ": " + e.what());
  }
  t0_ = t0;
  row_.resize(a.size());
  record(t0);
}

void TapeOutput::record(double t) {
  const FacetField<Vec3> a = accel_.at(t);
  for (std::size_t i = 0; i < row_.size(); ++i) row_[i] = frames_[i].to_patch(a[i]);
  try {
    writer_->append(t, row_);
  } catch (const TapeError& e) {
    throw RunError(name() + ": " + e.what());
  }
  t_last_ = t;
}

void TapeOutput::advance(double, double t_to) { record(t_to); }

void TapeOutput::finalize() {
  try {
    writer_->close();
  } catch (const TapeError& e) {
    throw RunError(name() + ": " + e.what());
  }
  samples_ = writer_->samples();
  bytes_ = writer_->bytes();
  Json j = Json::object();
  j["format"] = "tidesurf acceleration tape";
  j["format_version"] = int(Tape::kVersion);
  j["file"] = params_.string("file");
  j["bytes"] = bytes_;
  j["reader"] = "tidesurf::Tape::read (components/surface/tape_format.hpp documents the layout)";
  j["scenario_name"] = ctx_.scenario_name;
  j["scenario_file"] = ctx_.scenario_file;
  j["body_source"] = body_source_;
  j["facet_count"] = frames_.size();
  j["flat_facets"] = flat_facets_;
  j["sample_count"] = samples_;
  j["epoch"] = format_epoch_tdb(ctx_.epoch_tdb);
  j["time_note"] = "t_s = seconds from the epoch (perigee in the Apophis scenarios)";
  j["t_first_s"] = t0_;
  j["t_last_s"] = t_last_;
  j["sync_s"] = ctx_.sync;
  j["value"] = "net acceleration a_net = a_g + a_t - w_dot x r - w x (w x r) at the facet centroid, m/s^2, "
               "patch-frame components (a_x, a_y, a_z); a_z > 0 is lofting";
  j["frame"] = kFrameText;
  j["facet_order"] = "facet order of the shape file";
  Json& o = j["orientation"] = Json::object();
  if (attitude_.linked()) {
    o["attitude_start_q0123"] = quat_json(attitude_.at(t0_));
    if (t0_ <= 0.0 && t_last_ >= 0.0) o["attitude_t0_q0123"] = quat_json(attitude_.at(0.0));
    o["attitude_note"] = "unit quaternion inertial -> body, scalar first";
    if (earth_.linked() && t0_ <= 0.0 && t_last_ >= 0.0)
      o["earth_direction_body_t0"] = vec_json((attitude_.at(0.0) * earth_.at(0.0)).normalized());
  }
  write_file_atomic(json_path_, json_text(j));
}

std::vector<std::string> TapeOutput::summary() const {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: wrote %s (%zu facets x %zu samples, %.1f MB; %zu flat facets)", name().c_str(),
                path_.c_str(), frames_.size(), samples_, bytes_ / 1e6, flat_facets_);
  return {buf};
}

TIDESURF_REGISTER(TapeOutput)

}  // namespace tidesurf
