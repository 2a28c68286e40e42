// The acceleration tape (components/surface/tape_format.*) and the patch frame and slope
// (patch_frame.hpp): bit-exact round trip, the frame rules, interpolation, clear errors for
// damaged files, and patch_slope against the body-frame facet_slope.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include <zlib.h>

#include "components/surface/effective_acceleration.hpp"
#include "components/surface/patch_frame.hpp"
#include "components/surface/tape_format.hpp"
#include "framework/angles.hpp"

using namespace tidesurf;
using ::testing::HasSubstr;

namespace {

// A fresh folder of this test (ctest runs each test as its own process, in parallel).
std::string temp_dir(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("tidesurf_unit_tape_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::vector<PatchFrame> some_frames(std::size_t n, std::mt19937_64& g) {
  std::normal_distribution<double> d;
  std::vector<PatchFrame> f;
  for (std::size_t i = 0; i < n; ++i) f.push_back(patch_frame(Vec3(d(g), d(g), d(g)), Vec3(d(g), d(g), d(g))));
  return f;
}

// Writes a tape whose values include the awkward doubles (signed zero, subnormal, huge, tiny)
// and returns what was written.
struct Written {
  std::vector<PatchFrame> frames;
  std::vector<double> times;
  std::vector<std::vector<Vec3>> rows;
};
Written write_tape(const std::string& path, std::size_t n, std::size_t m) {
  std::mt19937_64 g(42);
  std::normal_distribution<double> d(0.0, 1e-4);
  Written w;
  w.frames = some_frames(n, g);
  TapeWriter writer(path, w.frames);
  for (std::size_t k = 0; k < m; ++k) {
    std::vector<Vec3> row(n);
    for (auto& v : row) v = Vec3(d(g), d(g), d(g));
    row[0] = Vec3(-0.0, std::numeric_limits<double>::denorm_min(), 1e300);
    const double t = -10800.0 + 60.0 * double(k) + (k == 1 ? 1e-7 : 0.0);  // not a round number
    writer.append(t, row);
    w.times.push_back(t);
    w.rows.push_back(row);
  }
  writer.close();
  return w;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::string error_reading(const std::string& path) {
  try {
    Tape::read(path);
  } catch (const TapeError& e) {
    return e.what();
  }
  return "(no error)";
}

std::vector<char> bytes_of(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(f), {});
}
void put_bytes(const std::string& path, const std::vector<char>& b) {
  std::ofstream(path, std::ios::binary).write(b.data(), std::streamsize(b.size()));
}

}  // namespace

TEST(TapeFormat, RoundTripIsBitExact) {
  const std::string dir = temp_dir("tape_roundtrip");
  const std::string path = dir + "/tape.bin";
  const Written w = write_tape(path, 17, 9);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  // Size from the documented layout: 64 + 72 N + M (8 + 24 N).
  EXPECT_EQ(std::filesystem::file_size(path), 64u + 72u * 17 + 9u * (8 + 24 * 17));
  const Tape t = Tape::read(path);
  ASSERT_EQ(t.facet_count(), 17u);
  ASSERT_EQ(t.sample_count(), 9u);
  for (std::size_t k = 0; k < 9; ++k) {
    EXPECT_TRUE(same_bits(t.times()[k], w.times[k]));
    for (std::size_t i = 0; i < 17; ++i)
      for (int c = 0; c < 3; ++c) EXPECT_TRUE(same_bits(t.sample(i, k)[c], w.rows[k][i][c])) << i << " " << k;
  }
  for (std::size_t i = 0; i < 17; ++i)
    for (int c = 0; c < 3; ++c) {
      EXPECT_TRUE(same_bits(t.frame(i).x[c], w.frames[i].x[c]));
      EXPECT_TRUE(same_bits(t.frame(i).y[c], w.frames[i].y[c]));
      EXPECT_TRUE(same_bits(t.frame(i).z[c], w.frames[i].z[c]));
    }
  EXPECT_TRUE(std::signbit(t.sample(0, 3).x()));  // -0.0 survives
  const FacetHistory h = t.facet_history(5);
  ASSERT_EQ(h.t.size(), 9u);
  EXPECT_TRUE(same_bits(h.a[4].y(), w.rows[4][5].y()));
}

TEST(TapeFormat, InterpolatesLinearlyAndRefusesOutsideTheSpan) {
  const std::string dir = temp_dir("tape_interp");
  const Written w = write_tape(dir + "/tape.bin", 3, 4);
  const Tape t = Tape::read(dir + "/tape.bin");
  const double tm = 0.25 * w.times[2] + 0.75 * w.times[3];
  const Vec3 expect = 0.25 * w.rows[2][1] + 0.75 * w.rows[3][1];
  // Linear blend of two samples: exact to a few ulps of the values (1e-4 m/s^2 scale).
  EXPECT_LT((t.at(1, tm) - expect).norm(), 1e-18);
  EXPECT_EQ(t.at(2, w.times[0]), w.rows[0][2]);
  EXPECT_EQ(t.at(2, w.times[3]), w.rows[3][2]);
  EXPECT_THAT([&] { t.at(0, w.times[3] + 1.0); }, ::testing::Throws<TapeError>());
  try {
    t.at(0, w.times[0] - 30.0);
  } catch (const TapeError& e) {
    EXPECT_THAT(e.what(), HasSubstr("outside the recorded span"));
  }
  try {
    t.frame(3);
    FAIL();
  } catch (const TapeError& e) {
    EXPECT_THAT(e.what(), HasSubstr("facet 3 does not exist (the tape has 3 facets"));
  }
}

TEST(TapeFormat, DamagedFilesGiveClearErrors) {
  const std::string dir = temp_dir("tape_bad");
  const std::string good = dir + "/tape.bin";
  write_tape(good, 5, 6);
  const std::vector<char> b = bytes_of(good);

  EXPECT_THAT(error_reading(dir + "/missing.bin"), HasSubstr("cannot open"));

  std::vector<char> cut(b.begin(), b.end() - 100);
  put_bytes(dir + "/cut.bin", cut);
  EXPECT_THAT(error_reading(dir + "/cut.bin"), HasSubstr("truncated"));
  EXPECT_THAT(error_reading(dir + "/cut.bin"), HasSubstr("5 facets x 6 samples"));

  put_bytes(dir + "/tiny.bin", std::vector<char>(b.begin(), b.begin() + 20));
  EXPECT_THAT(error_reading(dir + "/tiny.bin"), HasSubstr("shorter than the 64-byte header"));

  std::vector<char> flip = b;
  flip[flip.size() - 7] ^= 0x10;  // one bit of the last record
  put_bytes(dir + "/flip.bin", flip);
  EXPECT_THAT(error_reading(dir + "/flip.bin"), HasSubstr("payload checksum mismatch"));

  std::vector<char> head = b;
  head[17] ^= 0x01;  // facet count
  put_bytes(dir + "/head.bin", head);
  EXPECT_THAT(error_reading(dir + "/head.bin"), HasSubstr("header checksum mismatch"));

  std::vector<char> magic = b;
  magic[0] = 'X';
  put_bytes(dir + "/magic.bin", magic);
  EXPECT_THAT(error_reading(dir + "/magic.bin"), HasSubstr("not a tidesurf tape"));

  std::vector<char> longer = b;
  longer.push_back(0);
  put_bytes(dir + "/long.bin", longer);
  EXPECT_THAT(error_reading(dir + "/long.bin"), HasSubstr("1 unexpected bytes after the last record"));
}

TEST(TapeFormat, HeaderFieldsSitWhereTheFormatSaysAndANewerVersionIsRefused) {
  const std::string dir = temp_dir("tape_header");
  write_tape(dir + "/tape.bin", 4, 3);
  std::vector<char> b = bytes_of(dir + "/tape.bin");
  ASSERT_GE(b.size(), 64u);
  auto u32 = [&](std::size_t off) { std::uint32_t v; std::memcpy(&v, b.data() + off, 4); return v; };
  auto u64 = [&](std::size_t off) { std::uint64_t v; std::memcpy(&v, b.data() + off, 8); return v; };
  EXPECT_EQ(std::string(b.data(), 8), "TIDETAPE");
  EXPECT_EQ(u32(8), Tape::kVersion);
  EXPECT_EQ(u32(12), 64u);
  EXPECT_EQ(u64(16), 4u);                   // facets
  EXPECT_EQ(u64(24), 3u);                   // samples
  EXPECT_EQ(u32(32), 1u);                   // net acceleration, 3 float64 per facet
  EXPECT_EQ(u32(36), 1u);                   // time-major
  EXPECT_EQ(u64(48), 72 * 4 + 3 * (8 + 24 * 4));  // payload bytes
  EXPECT_EQ(b.size(), 64 + u64(48));
  EXPECT_EQ(u32(60), static_cast<std::uint32_t>(crc32(0L, reinterpret_cast<const Bytef*>(b.data()), 60)));
  EXPECT_EQ(u32(40), static_cast<std::uint32_t>(crc32(0L, reinterpret_cast<const Bytef*>(b.data() + 64),
                                                      static_cast<uInt>(b.size() - 64))));
  // A tape from a newer writer, its header otherwise intact: refused by version, not by checksum.
  const std::uint32_t v2 = Tape::kVersion + 1;
  std::memcpy(b.data() + 8, &v2, 4);
  const auto crc = static_cast<std::uint32_t>(crc32(0L, reinterpret_cast<const Bytef*>(b.data()), 60));
  std::memcpy(b.data() + 60, &crc, 4);
  put_bytes(dir + "/v2.bin", b);
  EXPECT_THAT(error_reading(dir + "/v2.bin"), HasSubstr("format version 2 is not supported"));
}

TEST(TapeFormat, WriterRefusesBadRecordsAndLeavesNoHalfFile) {
  const std::string dir = temp_dir("tape_writer");
  std::mt19937_64 g(1);
  {
    TapeWriter w(dir + "/tape.bin", some_frames(2, g));
    w.append(0.0, {Vec3::Zero(), Vec3::Zero()});
    EXPECT_THROW(w.append(0.0, {Vec3::Zero(), Vec3::Zero()}), TapeError);  // not after the previous
    EXPECT_THROW(w.append(1.0, {Vec3::Zero()}), TapeError);                // wrong count
    EXPECT_TRUE(std::filesystem::exists(dir + "/tape.bin.tmp"));
  }  // destroyed without close(): the run failed
  EXPECT_FALSE(std::filesystem::exists(dir + "/tape.bin"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/tape.bin.tmp"));
}

TEST(TapeFormat, PatchFrameFollowsTheDownslopeDirection) {
  // A facet tilted by 20 deg about y under a_net = -g z: downslope is along the tangential
  // part of a_net, so the initial patch acceleration is (g sin 20, 0, -g cos 20).
  const double th = deg_to_rad(20.0), gz = 1e-4;
  const Vec3 n(std::sin(th), 0.0, std::cos(th));
  const PatchFrame f = patch_frame(n, Vec3(0.0, 0.0, -gz));
  const Vec3 p = f.to_patch(Vec3(0.0, 0.0, -gz));
  EXPECT_NEAR(p.x(), gz * std::sin(th), 1e-18);
  EXPECT_NEAR(p.y(), 0.0, 1e-18);
  EXPECT_NEAR(p.z(), -gz * std::cos(th), 1e-18);
  EXPECT_NEAR(patch_slope(p), th, 1e-14);  // initial slope
  EXPECT_NEAR(f.z.cross(f.x).dot(f.y), 1.0, 1e-15);    // right-handed
  EXPECT_NEAR((f.to_body(p) - Vec3(0, 0, -gz)).norm(), 0.0, 1e-18);
  // Flat facet: x is the body axis least aligned with n, projected (here n = z: x = body x).
  const PatchFrame flat = patch_frame(Vec3::UnitZ(), Vec3(0, 0, -gz));
  EXPECT_NEAR((flat.x - Vec3::UnitX()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((flat.y - Vec3::UnitY()).norm(), 0.0, 1e-15);
  const PatchFrame zero = patch_frame(Vec3(0.0, 1.0, 0.0), Vec3::Zero());
  EXPECT_NEAR(zero.x.dot(zero.z), 0.0, 1e-15);
  EXPECT_TRUE(zero.x.allFinite());
}

TEST(PatchFrame, PatchSlopeIsTheFacetSlopeInThePatchFrame) {
  // The same angle from either side: body-frame (normal, a_net) or patch-frame components, to
  // a few ulps of the angle (the frame's rotation rounds); lofting exactly when above pi/2.
  std::mt19937_64 g(7);
  std::normal_distribution<double> d;
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 n = Vec3(d(g), d(g), d(g)).normalized();
    const Vec3 a = 1e-4 * Vec3(d(g), d(g), d(g));
    const PatchFrame f = patch_frame(n, a);
    const FacetSlope body = facet_slope(n, a);
    const double patch = patch_slope(f.to_patch(a));
    worst = std::max(worst, std::fabs(patch - body.slope));
    EXPECT_EQ(patch > constants::pi / 2, body.lofting) << i;
  }
  EXPECT_LT(worst, 1e-14);
  // Cardinal cases, exact: pressed straight down, sideways, pulled straight off.
  EXPECT_EQ(patch_slope(Vec3(0, 0, -1)), 0.0);
  EXPECT_EQ(patch_slope(Vec3(1, 0, 0)), constants::pi / 2);
  EXPECT_EQ(patch_slope(Vec3(0, 0, 1)), constants::pi);
  EXPECT_EQ(patch_slope(Vec3(1, 0, -1)), constants::pi / 4);
  // It is the expression the DEM patch and the response table used before (bitwise).
  for (int i = 0; i < 100; ++i) {
    const Vec3 a(d(g), d(g), d(g));
    EXPECT_EQ(patch_slope(a), std::atan2(std::hypot(a.x(), a.y()), -a.z())) << i;
  }
}
