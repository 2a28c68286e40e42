// Shared by the fuzz harnesses: the input as a file (the readers take paths), and the rule
// every harness enforces: a reader may reject its input with its documented error, but must
// never crash, hang, leak or overflow (libFuzzer and the sanitizers report those).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace tidesurf::fuzz {

/// Write the input to a per-process file with this suffix and return its path.
inline std::string as_file(const uint8_t* data, size_t size, const std::string& suffix) {
  static const std::string dir = [] {
    const char* t = std::getenv("TMPDIR");
    return std::string(t && *t ? t : "/tmp");
  }();
  std::string path = dir + "/tidesurf_fuzz_" + std::to_string(::getpid()) + suffix;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();  // the harness itself cannot work: not a finding in the reader
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

/// The rule for a file reader: `read(path)` on the input either returns or throws its documented
/// error `Error`; anything else propagates (an uncaught exception is a finding).
template <class Error, class Read>
int reads_or_rejects(const uint8_t* data, size_t size, const std::string& suffix, Read read) {
  const std::string path = as_file(data, size, suffix);
  try {
    read(path);
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace tidesurf::fuzz

// A harness is written once as TIDESURF_FUZZ_TARGET(name) { ... }. Under libFuzzer it is the
// binary's LLVMFuzzerTestOneInput; in the replay program (TIDESURF_FUZZ_REPLAY) every harness
// registers under its name, so one ordinary executable replays every corpus.
#ifdef TIDESURF_FUZZ_REPLAY
#include <functional>
#include <map>
namespace tidesurf::fuzz {
using Target = int (*)(const uint8_t*, size_t);
inline std::map<std::string, Target>& targets() {
  static std::map<std::string, Target> t;
  return t;
}
struct Register {
  Register(const char* name, Target t) { targets()[name] = t; }
};
}  // namespace tidesurf::fuzz
#define TIDESURF_FUZZ_TARGET(name)                                                       \
  static int fuzz_target_##name(const uint8_t* data, size_t size);                      \
  static const ::tidesurf::fuzz::Register fuzz_register_##name(#name, fuzz_target_##name); \
  static int fuzz_target_##name(const uint8_t* data, size_t size)
#else
#define TIDESURF_FUZZ_TARGET(name) extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
#endif
