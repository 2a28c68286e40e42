// Bed / checkpoint file: the complete DemSystem state, so that a resumed run is bitwise
// identical to an uninterrupted one.
// Layout (little-endian host order, doubles as IEEE-754 bits):
//   16 bytes magic "TIDESURF-DEM-BED", uint32 version, uint64 payload bytes, uint32 CRC-32
//   of the payload, then the payload (parameters, constants, clock, particle arrays, pair
//   list with histories, floor histories, reference positions, energy bookkeeping).
// Written to a private temporary and renamed over <path>, so a crash never leaves a torn file.
#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <type_traits>

#include "components/dem/engine/dem_system.hpp"
#include "framework/temp_path.hpp"  // not output_file.hpp: the engine links no framework code

namespace tidesurf::dem {

namespace {
constexpr char kMagic[17] = "TIDESURF-DEM-BED";
constexpr std::uint32_t kVersion = 5;  // 3: frozen flags and skipped time; 4: contact law; 5: active set

/// A pair as stored: the cached per-pair constants are recomputed on load.
struct PairRecord {
  std::int32_t i, j;
  double sx, sy;
};
static_assert(sizeof(PairRecord) == 24, "bed file layout");

struct Writer {
  std::vector<char> buf;
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable<T>::value, "POD only");
    const char* c = reinterpret_cast<const char*>(&v);
    buf.insert(buf.end(), c, c + sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    const char* c = reinterpret_cast<const char*>(v.data());
    buf.insert(buf.end(), c, c + v.size() * sizeof(T));
  }
  void str(const std::string& s) {
    put<std::uint64_t>(s.size());
    buf.insert(buf.end(), s.begin(), s.end());
  }
};

struct Reader {
  const std::vector<char>& buf;
  std::size_t pos = 0;
  std::string path;
  void need(std::size_t n) {
    if (n > buf.size() - pos)  // pos <= size always; this form cannot overflow
      throw DemFileError("DEM bed file " + path + ": truncated payload at byte " +
                         std::to_string(pos));
  }
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, buf.data() + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  template <class T>
  void vec(std::vector<T>& v, std::size_t expect = SIZE_MAX) {
    const auto n = get<std::uint64_t>();
    if (expect != SIZE_MAX && n != expect)
      throw DemFileError("DEM bed file " + path + ": array of " + std::to_string(n) +
                         " entries where " + std::to_string(expect) + " were expected");
    if (n > (buf.size() - pos) / sizeof(T))  // before the product, which could wrap
      throw DemFileError("DEM bed file " + path + ": array of " + std::to_string(n) +
                         " entries runs past the payload at byte " + std::to_string(pos));
    v.resize(n);
    std::memcpy(v.data(), buf.data() + pos, n * sizeof(T));
    pos += n * sizeof(T);
  }
  std::string str() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s(buf.data() + pos, n);
    pos += n;
    return s;
  }
};

// DemParams field by field (no struct padding in the file, so equal states give equal files).
#define TIDESURF_DEM_PARAM_DOUBLES(X)                                                     \
  X(Lx) X(Ly) X(ceiling) X(eps_n) X(eps_t) X(mu_s) X(mu_r) X(mu_t) X(beta)                  \
  X(expected_speed) X(max_overlap_fraction) X(k_n) X(steps_per_collision) X(dt) X(skin)     \
  X(overlap_stop_fraction) X(energy_growth_tolerance)

void put_params(Writer& w, const DemParams& p) {
#define X(f) w.put<double>(p.f);
  TIDESURF_DEM_PARAM_DOUBLES(X)
#undef X
  w.put<std::uint8_t>(p.floor ? 1 : 0);
  w.put<std::int32_t>(p.energy_check_interval);
  w.put<std::uint8_t>(static_cast<std::uint8_t>(p.contact_law));
  w.put<double>(p.seed_damping_min);
}

DemParams get_params(Reader& r, std::uint32_t version) {
  DemParams p;
#define X(f) p.f = r.get<double>();
  TIDESURF_DEM_PARAM_DOUBLES(X)
#undef X
  p.floor = r.get<std::uint8_t>() != 0;
  p.energy_check_interval = r.get<std::int32_t>();
  if (version >= 4) {
    const auto law = r.get<std::uint8_t>();
    if (law > static_cast<std::uint8_t>(ContactLaw::seed_table))
      throw DemFileError("DEM bed file " + r.path + ": unknown contact law " + std::to_string(law));
    p.contact_law = static_cast<ContactLaw>(law);
    p.seed_damping_min = r.get<double>();
  }
  return p;
}

std::uint32_t crc(const std::vector<char>& b) {
  uLong c = crc32(0L, Z_NULL, 0);
  std::size_t off = 0;
  while (off < b.size()) {  // crc32 takes a uInt length
    const std::size_t chunk = std::min<std::size_t>(b.size() - off, 1u << 30);
    c = crc32(c, reinterpret_cast<const Bytef*>(b.data() + off), static_cast<uInt>(chunk));
    off += chunk;
  }
  return static_cast<std::uint32_t>(c);
}
}  // namespace

void DemSystem::save(const std::string& path) const {
  Writer w;
  put_params(w, params_);
  w.put(c_.k_n); w.put(c_.k_t); w.put(c_.dt); w.put(c_.alpha_n); w.put(c_.alpha_t);
  w.put(c_.m_max); w.put(c_.m_min); w.put(c_.r_min); w.put(c_.r_max); w.put(c_.mu_ref);
  w.str(c_.rule);
  w.put(t_); w.put(nstep_); w.put(nrebuild_); w.put(max_overlap_);
  w.put(energy_.reference); w.put(energy_.work); w.put(energy_.work_abs);
  w.put(g_last_.x()); w.put(g_last_.y()); w.put(g_last_.z());
  for (const auto* v : {&p_.x, &p_.y, &p_.z, &p_.vx, &p_.vy, &p_.vz, &p_.wx, &p_.wy, &p_.wz,
                        &p_.fx, &p_.fy, &p_.fz, &p_.tx, &p_.ty, &p_.tz, &p_.radius, &p_.mass,
                        &p_.inertia, &pvx_, &pvy_, &pvz_, &pwx_, &pwy_, &pwz_, &xref_, &yref_,
                        &zref_, &ux0_, &uy0_, &uz0_})
    w.vec(*v);
  w.vec(p_.ix); w.vec(p_.iy); w.vec(p_.lofted);
  std::vector<PairRecord> rec(contacts_.pairs.size());
  for (std::size_t q = 0; q < rec.size(); ++q) {
    const auto& pr = contacts_.pairs.pairs[q];
    rec[q] = PairRecord{pr.i, pr.j, pr.sx, pr.sy};
  }
  w.vec(rec); w.vec(contacts_.pairs.history); w.vec(contacts_.pairs.touching);
  w.vec(contacts_.floor_history); w.vec(contacts_.floor_touch);
  w.vec(p_.frozen); w.put(quiet_.skipped_time);
  w.vec(active_.asleep); w.vec(active_.rest_checks); w.put(active_.slept_grain_steps);

  const std::string tmp = private_temp_path(path);  // beds live in caches shared by ranks
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw DemFileError("DEM bed file " + tmp + ": cannot open for writing");
    f.write(kMagic, 16);
    const std::uint32_t ver = kVersion;
    const std::uint64_t size = w.buf.size();
    const std::uint32_t sum = crc(w.buf);
    f.write(reinterpret_cast<const char*>(&ver), sizeof ver);
    f.write(reinterpret_cast<const char*>(&size), sizeof size);
    f.write(reinterpret_cast<const char*>(&sum), sizeof sum);
    f.write(w.buf.data(), static_cast<std::streamsize>(w.buf.size()));
    f.flush();
    if (!f) throw DemFileError("DEM bed file " + tmp + ": write failed (disk full?)");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw DemFileError("DEM bed file " + path + ": cannot rename " + tmp + " into place");
}

DemSystem DemSystem::load(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw DemFileError("DEM bed file " + path + ": cannot open (missing?)");
  char magic[16];
  std::uint32_t ver = 0, sum = 0;
  std::uint64_t size = 0;
  f.read(magic, 16);
  f.read(reinterpret_cast<char*>(&ver), sizeof ver);
  f.read(reinterpret_cast<char*>(&size), sizeof size);
  f.read(reinterpret_cast<char*>(&sum), sizeof sum);
  if (!f || std::memcmp(magic, kMagic, 16) != 0)
    throw DemFileError("DEM bed file " + path + ": not a tidesurf DEM bed (bad header)");
  if (ver < 1 || ver > kVersion)
    throw DemFileError("DEM bed file " + path + ": version " + std::to_string(ver) +
                       ", this build reads versions 1 to " + std::to_string(kVersion));
  // The header's size is checked against the file before anything is allocated from it.
  const auto header_end = f.tellg();
  f.seekg(0, std::ios::end);
  const auto file_end = f.tellg();
  f.seekg(header_end);
  if (header_end < 0 || file_end < header_end ||
      size != static_cast<std::uint64_t>(file_end - header_end))
    throw DemFileError("DEM bed file " + path + ": header says " + std::to_string(size) +
                       " payload bytes, the file holds " +
                       std::to_string(static_cast<long long>(file_end - header_end)));
  std::vector<char> buf(size);
  f.read(buf.data(), static_cast<std::streamsize>(size));
  if (!f || static_cast<std::uint64_t>(f.gcount()) != size)
    throw DemFileError("DEM bed file " + path + ": truncated (header says " +
                       std::to_string(size) + " payload bytes)");
  if (crc(buf) != sum)
    throw DemFileError("DEM bed file " + path + ": checksum mismatch (file corrupt)");

  Reader r{buf, 0, path};
  DemSystem s;
  // Version 1 stored DemParams as its raw in-memory struct (same build layout).
  s.params_ = (ver == 1) ? r.get<DemParams>() : get_params(r, ver);
  try {  // parameters out of range in a file are a bad file (no writer stores them)
    validate(s.params_);
  } catch (const DemParamError& e) {
    throw DemFileError("DEM bed file " + path + ": stored parameters are invalid (" + e.what() + ")");
  }
  s.c_.k_n = r.get<double>(); s.c_.k_t = r.get<double>(); s.c_.dt = r.get<double>();
  s.c_.alpha_n = r.get<double>(); s.c_.alpha_t = r.get<double>();
  s.c_.m_max = r.get<double>(); s.c_.m_min = r.get<double>();
  s.c_.r_min = r.get<double>(); s.c_.r_max = r.get<double>();
  if (ver >= 4) s.c_.mu_ref = r.get<double>();
  if (!(s.c_.mu_ref >= 0) || !std::isfinite(s.c_.mu_ref))
    throw DemFileError("DEM bed file " + path + ": contact reference mass " +
                       std::to_string(s.c_.mu_ref) + " kg is not >= 0");
  s.c_.rule = r.str();
  s.t_ = r.get<double>(); s.nstep_ = r.get<std::int64_t>(); s.nrebuild_ = r.get<std::int64_t>();
  s.max_overlap_ = r.get<double>();
  s.energy_.reference = r.get<double>(); s.energy_.work = r.get<double>(); s.energy_.work_abs = r.get<double>();
  const double gx = r.get<double>(), gy = r.get<double>(), gz = r.get<double>();
  s.g_last_ = Vec3(gx, gy, gz);
  r.vec(s.p_.x);
  const std::size_t n = s.p_.x.size();
  for (auto* v : {&s.p_.y, &s.p_.z, &s.p_.vx, &s.p_.vy, &s.p_.vz, &s.p_.wx, &s.p_.wy, &s.p_.wz,
                  &s.p_.fx, &s.p_.fy, &s.p_.fz, &s.p_.tx, &s.p_.ty, &s.p_.tz, &s.p_.radius,
                  &s.p_.mass, &s.p_.inertia, &s.pvx_, &s.pvy_, &s.pvz_, &s.pwx_, &s.pwy_,
                  &s.pwz_, &s.xref_, &s.yref_, &s.zref_, &s.ux0_, &s.uy0_, &s.uz0_})
    r.vec(*v, n);
  r.vec(s.p_.ix, n); r.vec(s.p_.iy, n); r.vec(s.p_.lofted, n);
  std::vector<PairRecord> rec;
  r.vec(rec);
  r.vec(s.contacts_.pairs.history, rec.size());
  r.vec(s.contacts_.pairs.touching, rec.size());
  r.vec(s.contacts_.floor_history, n); r.vec(s.contacts_.floor_touch, n);
  if (ver >= 3) {
    r.vec(s.p_.frozen, n);
    s.quiet_.skipped_time = r.get<double>();
  } else {
    s.p_.frozen.assign(n, 0);
  }
  if (ver >= 5) {
    r.vec(s.active_.asleep, n);
    r.vec(s.active_.rest_checks, n);
    s.active_.slept_grain_steps = r.get<std::int64_t>();
  } else {
    s.active_.asleep.assign(n, 0);
    s.active_.rest_checks.assign(n, 0);
  }
  if (r.pos != buf.size())
    throw DemFileError("DEM bed file " + path + ": " + std::to_string(buf.size() - r.pos) +
                       " unexpected trailing bytes");
  s.contacts_.pairs.pairs.resize(rec.size());
  for (std::size_t k = 0; k < rec.size(); ++k) {
    const PairRecord& q = rec[k];
    if (q.i < 0 || q.j <= q.i || static_cast<std::size_t>(q.j) >= n)
      throw DemFileError("DEM bed file " + path + ": pair (" + std::to_string(q.i) + ", " +
                         std::to_string(q.j) + ") out of range for " + std::to_string(n) +
                         " particles");
    // As build_pair_list sets them, so the cached values are bitwise the same.
    s.contacts_.pairs.pairs[k] = make_pair(s.p_, q.i, q.j, q.sx, q.sy, s.c_.mu_ref);
  }
  s.contacts_.pairs.index(n);
  // Results are recomputed at the next force evaluation; only touching flags gate them.
  s.accel_ = [](double) { return Vec3::Zero(); };
  return s;
}

}  // namespace tidesurf::dem
