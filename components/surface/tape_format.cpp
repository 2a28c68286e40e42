#include "components/surface/tape_format.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace tidesurf {

namespace {

constexpr char kMagic[8] = {'T', 'I', 'D', 'E', 'T', 'A', 'P', 'E'};
constexpr std::uint32_t kValueNetAcceleration = 1;
constexpr std::uint32_t kLayoutTimeMajor = 1;

// The format is little-endian; values are copied as raw bytes, so the host must be too (every
// platform tidesurf builds on is). Checked once instead of byte-swapping everything.
void require_little_endian() {
  const std::uint16_t probe = 1;
  unsigned char b;
  std::memcpy(&b, &probe, 1);
  if (b != 1) throw TapeError("tidesurf tapes are little-endian and this host is big-endian (not supported)");
}

std::uint32_t crc32_of(std::uint32_t crc, const void* p, std::size_t n) {
  const auto* c = static_cast<const Bytef*>(p);
  while (n > 0) {  // zlib takes uInt lengths: feed large buffers in chunks
    const uInt chunk = uInt(std::min<std::size_t>(n, 1u << 30));
    crc = std::uint32_t(::crc32(crc, c, chunk));
    c += chunk;
    n -= chunk;
  }
  return crc;
}

template <class T>
void put_at(unsigned char* h, std::size_t off, T v) {
  std::memcpy(h + off, &v, sizeof v);
}
template <class T>
T get_at(const unsigned char* h, std::size_t off) {
  T v;
  std::memcpy(&v, h + off, sizeof v);
  return v;
}

std::size_t payload_bytes(std::uint64_t n, std::uint64_t m) { return 72 * n + m * (8 + 24 * n); }

}  // namespace

// ---------------------------------------------------------------------------------------------

const PatchFrame& Tape::frame(std::size_t facet) const {
  check_facet(facet);
  return frames_[facet];
}

void Tape::check_facet(std::size_t facet) const {
  if (facet >= frames_.size())
    throw TapeError("tape: facet " + std::to_string(facet) + " does not exist (the tape has " +
                    std::to_string(frames_.size()) + " facets, 0 .. " + std::to_string(frames_.size() - 1) + ")");
}

Vec3 Tape::sample(std::size_t facet, std::size_t k) const {
  check_facet(facet);
  if (k >= times_.size())
    throw TapeError("tape: sample " + std::to_string(k) + " does not exist (" + std::to_string(times_.size()) +
                    " samples)");
  const double* p = data_.data() + (k * frames_.size() + facet) * 3;
  return {p[0], p[1], p[2]};
}

FacetHistory Tape::facet_history(std::size_t facet) const {
  check_facet(facet);
  FacetHistory h;
  h.t = times_;
  h.a.reserve(times_.size());
  for (std::size_t k = 0; k < times_.size(); ++k) h.a.push_back(sample(facet, k));
  return h;
}

namespace {
// Linear interpolation of samples(k) at t inside [times.front(), times.back()]: one formula
// for Tape::at and FacetHistory::at, so a drive gives the same numbers from either.
template <class Sample>
Vec3 interpolate(const std::vector<double>& times, double t, const Sample& sample) {
  if (times.size() == 1 || t <= times.front()) return sample(0);
  if (t >= times.back()) return sample(times.size() - 1);
  const std::size_t k = std::size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin());
  const double w = (t - times[k - 1]) / (times[k] - times[k - 1]);
  const Vec3 a = sample(k - 1), b = sample(k);
  return a + w * (b - a);
}
}  // namespace

Vec3 FacetHistory::at(double time) const {
  if (this->t.empty()) throw TapeError("facet history: no samples");
  return interpolate(this->t, time, [this](std::size_t k) { return a[k]; });
}

Vec3 Tape::at(std::size_t facet, double t) const {
  check_facet(facet);
  if (times_.empty()) throw TapeError("tape: no samples");
  const double tol = 1e-9 * std::max(1.0, std::abs(t));
  if (!(t >= times_.front() - tol && t <= times_.back() + tol)) {
    std::ostringstream m;
    m.precision(12);
    m << "tape: t = " << t << " s is outside the recorded span [" << times_.front() << ", " << times_.back()
      << "] s";
    throw TapeError(m.str());
  }
  return interpolate(times_, t, [&](std::size_t k) { return sample(facet, k); });
}

Tape Tape::read(const std::string& path) {
  require_little_endian();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TapeError("tape " + path + ": cannot open (does the file exist? output.tape writes DIR/tape.bin)");
  in.seekg(0, std::ios::end);
  const std::size_t size = std::size_t(in.tellg());
  in.seekg(0);
  auto bad = [&](const std::string& what) { return TapeError("tape " + path + ": " + what); };
  if (size < kHeaderBytes)
    throw bad("truncated: " + std::to_string(size) + " bytes, shorter than the " + std::to_string(kHeaderBytes) +
              "-byte header");
  unsigned char h[kHeaderBytes];
  in.read(reinterpret_cast<char*>(h), kHeaderBytes);
  if (std::memcmp(h, kMagic, 8) != 0) throw bad("not a tidesurf tape (the file does not start with \"TIDETAPE\")");
  if (get_at<std::uint32_t>(h, 60) != crc32_of(0, h, 60))
    throw bad("header checksum mismatch: the header is corrupted");
  const auto version = get_at<std::uint32_t>(h, 8);
  if (version == 0 || version > kVersion)
    throw bad("format version " + std::to_string(version) + " is not supported by this reader (it reads version " +
              std::to_string(kVersion) + "); use a tidesurf at least as new as the writer");
  if (get_at<std::uint32_t>(h, 12) != kHeaderBytes) throw bad("unexpected header size");
  if (get_at<std::uint32_t>(h, 32) != kValueNetAcceleration || get_at<std::uint32_t>(h, 36) != kLayoutTimeMajor)
    throw bad("unknown value kind or layout in the header");
  const auto n = get_at<std::uint64_t>(h, 16), m = get_at<std::uint64_t>(h, 24);
  const auto declared = get_at<std::uint64_t>(h, 48);
  // Guard the size arithmetic against absurd counts before multiplying.
  if (n > (std::uint64_t(1) << 32) || m > (std::uint64_t(1) << 32) || declared != payload_bytes(n, m))
    throw bad("inconsistent header (facets " + std::to_string(n) + ", samples " + std::to_string(m) + ")");
  const std::size_t expected = kHeaderBytes + declared;
  if (size < expected)
    throw bad("truncated: " + std::to_string(size) + " bytes, expected " + std::to_string(expected) + " for " +
              std::to_string(n) + " facets x " + std::to_string(m) + " samples (was the writing run interrupted?)");
  if (size > expected)
    throw bad(std::to_string(size - expected) + " unexpected bytes after the last record (expected " +
              std::to_string(expected) + " bytes)");
  std::vector<double> payload(declared / 8);
  in.read(reinterpret_cast<char*>(payload.data()), std::streamsize(declared));
  if (!in) throw bad("read error");
  if (crc32_of(0, payload.data(), declared) != get_at<std::uint32_t>(h, 40))
    throw bad("payload checksum mismatch: the file is corrupted");

  Tape tape;
  tape.frames_.resize(n);
  const double* p = payload.data();
  for (std::size_t i = 0; i < n; ++i, p += 9) {
    tape.frames_[i].x = Vec3(p[0], p[1], p[2]);
    tape.frames_[i].y = Vec3(p[3], p[4], p[5]);
    tape.frames_[i].z = Vec3(p[6], p[7], p[8]);
  }
  tape.times_.resize(m);
  tape.data_.resize(m * n * 3);
  for (std::size_t k = 0; k < m; ++k) {
    tape.times_[k] = *p++;
    if (!std::isfinite(tape.times_[k]) || (k > 0 && !(tape.times_[k] > tape.times_[k - 1])))
      throw bad("sample times are not finite and strictly increasing at record " + std::to_string(k));
    std::memcpy(tape.data_.data() + k * n * 3, p, n * 3 * sizeof(double));
    p += n * 3;
  }
  return tape;
}

// ---------------------------------------------------------------------------------------------

TapeWriter::TapeWriter(const std::string& path, std::vector<PatchFrame> frames)
    : path_(path), tmp_(path + ".tmp"), n_(frames.size()) {
  require_little_endian();
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw TapeError("tape " + path_ + ": cannot write " + tmp_ + " (is the output folder writable?)");
  const unsigned char zero[Tape::kHeaderBytes] = {};
  out_.write(reinterpret_cast<const char*>(zero), Tape::kHeaderBytes);  // filled in by close()
  buf_.reserve(1 + 3 * n_);
  for (const auto& f : frames) {
    const double v[9] = {f.x.x(), f.x.y(), f.x.z(), f.y.x(), f.y.y(), f.y.z(), f.z.x(), f.z.y(), f.z.z()};
    put(v, sizeof v);
  }
}

TapeWriter::~TapeWriter() {
  if (!closed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void TapeWriter::put(const void* p, std::size_t n) {
  out_.write(static_cast<const char*>(p), std::streamsize(n));
  crc_ = crc32_of(crc_, p, n);
}

void TapeWriter::append(double t, const std::vector<Vec3>& a) {
  if (closed_) throw TapeError("tape " + path_ + ": append after close");
  if (a.size() != n_)
    throw TapeError("tape " + path_ + ": record with " + std::to_string(a.size()) + " values, expected " +
                    std::to_string(n_));
  if (!std::isfinite(t) || (samples_ > 0 && !(t > t_last_)))
    throw TapeError("tape " + path_ + ": record times must be finite and increasing (got " + std::to_string(t) +
                    " s after " + std::to_string(t_last_) + " s)");
  buf_.clear();
  buf_.push_back(t);
  for (const auto& v : a) {
    buf_.push_back(v.x());
    buf_.push_back(v.y());
    buf_.push_back(v.z());
  }
  put(buf_.data(), buf_.size() * sizeof(double));
  t_last_ = t;
  ++samples_;
}

std::size_t TapeWriter::bytes() const { return Tape::kHeaderBytes + payload_bytes(n_, samples_); }

void TapeWriter::close() {
  if (closed_) return;
  unsigned char h[Tape::kHeaderBytes] = {};
  std::memcpy(h, kMagic, 8);
  put_at<std::uint32_t>(h, 8, Tape::kVersion);
  put_at<std::uint32_t>(h, 12, std::uint32_t(Tape::kHeaderBytes));
  put_at<std::uint64_t>(h, 16, n_);
  put_at<std::uint64_t>(h, 24, samples_);
  put_at<std::uint32_t>(h, 32, kValueNetAcceleration);
  put_at<std::uint32_t>(h, 36, kLayoutTimeMajor);
  put_at<std::uint32_t>(h, 40, crc_);
  put_at<std::uint64_t>(h, 48, payload_bytes(n_, samples_));
  put_at<std::uint32_t>(h, 60, crc32_of(0, h, 60));
  out_.seekp(0);
  out_.write(reinterpret_cast<const char*>(h), Tape::kHeaderBytes);
  out_.close();
  if (!out_) throw TapeError("tape " + path_ + ": write failed (disk full?)");
  std::filesystem::rename(tmp_, path_);
  closed_ = true;
}

}  // namespace tidesurf
