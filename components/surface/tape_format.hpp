// Acceleration tapes: each facet's net surface acceleration in its local patch frame at every
// sync time, written once by the dynamics stage (output.tape) and read back by DEM patches, so
// that rerunning DEM never recomputes the dynamics and every MPI rank reads the same file.
//
// Patch frame of a facet (body-frame unit vectors, fixed for the whole window):
//   z = outward unit normal n;
//   x = initial downslope direction: the tangential part of a_net at the window start,
//       a_tan = a_net - (a_net . n) n, normalised (the way a grain on the facet is pulled along
//       the surface, i.e. downhill). A flat facet (|a_tan| <= 1e-12 |a_net|, or a_net = 0) has
//       no downslope direction: x is then the body axis least aligned with n, projected on the
//       facet plane and normalised (deterministic, documented);
//   y = z x x (right-handed).
// The patch-frame acceleration is (a . x, a . y, a . z): a_z < 0 presses grains on the surface,
// a_z > 0 is lofting; the slope is patch_slope(a) = atan2(hypot(a_x, a_y), -a_z) (patch_frame.hpp),
// with a_y = 0 at the window start.
//
// File format, version 1 (all numbers little-endian; doubles IEEE-754 binary64):
//   header, 64 bytes:
//     0  char[8] magic "TIDETAPE"
//     8  u32     format version (1)
//    12  u32     header size in bytes (64)
//    16  u64     facet count N
//    24  u64     sample count M
//    32  u32     value kind: 1 = net acceleration, 3 float64 per facet, m/s^2, patch frame
//    36  u32     layout: 1 = time-major records
//    40  u32     CRC-32 (zlib / ISO-HDLC) of the payload (every byte after the header)
//    44  u32     reserved, 0
//    48  u64     payload size in bytes = 72 N + M (8 + 24 N)
//    56  u32     reserved, 0
//    60  u32     CRC-32 of header bytes [0, 60)
//   payload:
//     frames:  N x 9 float64: facet i's x, y, z axes (body-frame components), facet order of the mesh
//     records: M x (1 + 3 N) float64: time t_k (s from the epoch, strictly increasing), then
//              (a_x, a_y, a_z) of facets 0 .. N-1
// Readers reject a wrong magic, a newer version, a damaged header, a truncated or over-long
// file and a checksum mismatch, each with a message naming the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/surface/patch_frame.hpp"
#include "framework/math.hpp"

namespace tidesurf {

class TapeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One facet's recorded history.
struct FacetHistory {
  std::vector<double> t;  ///< s from the epoch
  std::vector<Vec3> a;    ///< patch-frame net acceleration, m/s^2
  /// Linear interpolation between samples as Tape::at (the same numbers), t clamped to the span.
  Vec3 at(double t) const;
};

class Tape {
 public:
  static constexpr std::uint32_t kVersion = 1;
  static constexpr std::size_t kHeaderBytes = 64;

  /// Read and verify a tape file (throws TapeError naming the file and the problem).
  static Tape read(const std::string& path);

  std::size_t facet_count() const { return frames_.size(); }
  std::size_t sample_count() const { return times_.size(); }
  const std::vector<double>& times() const { return times_; }
  const PatchFrame& frame(std::size_t facet) const;
  /// Patch-frame acceleration of `facet` at sample k.
  Vec3 sample(std::size_t facet, std::size_t k) const;
  FacetHistory facet_history(std::size_t facet) const;
  /// Linear interpolation between samples; t must lie in [times().front(), times().back()]
  /// (1e-9 relative slack), else TapeError.
  Vec3 at(std::size_t facet, double t) const;

 private:
  void check_facet(std::size_t facet) const;
  std::vector<double> times_;
  std::vector<PatchFrame> frames_;
  std::vector<double> data_;  ///< time-major: data_[(k N + i) 3 + c]
};

/// Streams a tape to `path` (through path + ".tmp", renamed on close(), so a reader never sees
/// half a tape; an unclosed writer removes its temporary file).
class TapeWriter {
 public:
  TapeWriter(const std::string& path, std::vector<PatchFrame> frames);
  ~TapeWriter();
  TapeWriter(const TapeWriter&) = delete;
  TapeWriter& operator=(const TapeWriter&) = delete;

  /// One record: time t (after the previous one) and N patch-frame accelerations.
  void append(double t, const std::vector<Vec3>& patch_acceleration);
  /// Write the header (counts, checksums) and publish the file.
  void close();
  std::size_t samples() const { return samples_; }
  std::size_t bytes() const;

 private:
  void put(const void* p, std::size_t n);
  std::string path_, tmp_;
  std::size_t n_ = 0, samples_ = 0;
  std::ofstream out_;
  std::uint32_t crc_ = 0;
  double t_last_ = 0.0;
  bool closed_ = false;
  std::vector<double> buf_;
};

}  // namespace tidesurf
