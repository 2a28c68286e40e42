#include "components/gravity/gravity_component_base.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "framework/digest.hpp"
#include "framework/output_file.hpp"
#include <cmath>
#include <cstdio>

namespace tidesurf {

void GravityComponentBase::declare_common(ParameterSet& p) {
  p.boolean("cache", "true",
            "Keep the field at the facet centroids in $TIDESURF_CACHE (default ~/.cache/tidesurf), keyed by a digest "
            "of the shape, density, model and parameters, so reruns and sweep cases evaluate it once.");
}

std::vector<Port> GravityComponentBase::gravity_inputs() {
  return {Port::reads(channels::body_model, "Shape and mass properties")};
}

std::vector<Port> GravityComponentBase::gravity_outputs() {
  return {Port::writes(channels::body_gravity_field), Port::writes(channels::surface_gravity),
          Port::writes(channels::surface_potential)};
}

void GravityComponentBase::connect(Bus& bus) {
  body_ = bus.input(channel(channels::body_model), name());
  field_signal_ = std::make_shared<ConstantSignal<GravityFieldPtr>>(nullptr);
  gravity_signal_ = std::make_shared<ConstantSignal<FacetField<Vec3>>>(FacetField<Vec3>{});
  potential_signal_ = std::make_shared<ConstantSignal<FacetField<double>>>(FacetField<double>{});
  bus.publish(channel(channels::body_gravity_field), name(), field_signal_);
  bus.publish(channel(channels::surface_gravity), name(), gravity_signal_);
  bus.publish(channel(channels::surface_potential), name(), potential_signal_);
}

namespace {

// The field at the centroids depends only on the shape, the density, the model and its
// parameters: cache it on disk under a digest of exactly those, so that the 30 orientations of
// a sweep, or a rerun, evaluate it once. Any change of input changes the digest.
std::string cache_path(const std::string& type, const Parameters& p, const BodyModel& b) {
  const char* dir = std::getenv("TIDESURF_CACHE");
  const char* home = std::getenv("HOME");
  std::string root = dir ? dir : home ? std::string(home) + "/.cache/tidesurf" : "";
  if (root.empty()) return "";
  std::string key = type + "|" + std::to_string(constants::G) + "|";
  for (const auto& [k, v] : p.resolved()) key += k + "=" + v + ";";
  key.append(reinterpret_cast<const char*>(&b.density), sizeof b.density);
  key.append(reinterpret_cast<const char*>(b.mesh.vertices.data()), b.mesh.vertices.size() * sizeof(Vec3));
  key.append(reinterpret_cast<const char*>(b.mesh.facets.data()), b.mesh.facets.size() * sizeof(b.mesh.facets[0]));
  return root + "/gravity_" + fnv1a_hex(key) + ".bin";
}

bool load_cache(const std::string& path, size_t n, std::vector<FieldValue>& out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  std::uint64_t count = 0;
  f.read(reinterpret_cast<char*>(&count), sizeof count);
  if (!f || count != n) return false;
  out.resize(n);
  for (auto& v : out) {
    double d[5];
    f.read(reinterpret_cast<char*>(d), sizeof d);
    v.potential = d[0];
    v.acceleration = Vec3(d[1], d[2], d[3]);
    v.laplacian = d[4];
  }
  return static_cast<bool>(f);
}

void save_cache(const std::string& path, const std::vector<FieldValue>& values) {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  std::string tmp = private_temp_path(path);
  {
    std::ofstream f(tmp, std::ios::binary);
    std::uint64_t count = values.size();
    f.write(reinterpret_cast<const char*>(&count), sizeof count);
    for (const auto& v : values) {
      double d[5] = {v.potential, v.acceleration.x(), v.acceleration.y(), v.acceleration.z(), v.laplacian};
      f.write(reinterpret_cast<const char*>(d), sizeof d);
    }
    f.close();
    if (!f) {  // a cache that cannot be written is only a lost saving, but never a cut-off one
      std::filesystem::remove(tmp, ec);
      return;
    }
  }
  std::filesystem::rename(tmp, path, ec);
}

}  // namespace

void GravityComponentBase::initialize(double) {
  using Clock = std::chrono::steady_clock;
  const BodyModel& body = *body_.value();
  auto t0 = Clock::now();
  std::shared_ptr<const GravityField> field = make_field(body);
  auto t1 = Clock::now();
  std::vector<FieldValue> values;
  const std::string cache = params_.boolean("cache") ? cache_path(type(), params_, body) : "";
  cached_ = !cache.empty() && load_cache(cache, body.facet_count(), values);
  if (!cached_) {
    values = field->evaluate(body.centroids);
    if (!cache.empty()) save_cache(cache, values);
  }
  auto t2 = Clock::now();
  FacetField<Vec3> g(values.size());
  FacetField<double> u(values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    g[i] = values[i].acceleration;
    u[i] = values[i].potential;
    if (!g[i].allFinite() || !std::isfinite(u[i]))
      throw RunError(name() + ": gravity at the centroid of facet " + std::to_string(i) + " is not finite");
  }
  gravity_signal_->set(std::move(g));
  potential_signal_->set(std::move(u));
  field_signal_->set(field);
  description_ = field->describe();
  facets_ = values.size();
  build_s_ = std::chrono::duration<double>(t1 - t0).count();
  eval_s_ = std::chrono::duration<double>(t2 - t1).count();
}

std::vector<std::string> GravityComponentBase::summary() const {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s: %s field at %zu centroids (build %.3f s, %s %.3f s)", name().c_str(),
                description_.c_str(), facets_, build_s_, cached_ ? "read from the cache in" : "evaluation", eval_s_);
  return {buf};
}

}  // namespace tidesurf
