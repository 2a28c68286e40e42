// Replays a fuzz corpus through a harness without libFuzzer: `fuzz_replay HARNESS PATH...`
// runs every file under the folders (or the files) given, in sorted order, once. Built with the
// ordinary compiler so the committed corpus runs as a ctest test on every build; a crash or an
// escaping exception fails the test.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_common.hpp"

namespace tidesurf::fuzz {
void make_seeds(const std::string& corpus);
}

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--make-seeds") {
    tidesurf::fuzz::make_seeds(argv[2]);
    return 0;
  }
  auto& targets = tidesurf::fuzz::targets();
  if (argc < 3 || !targets.count(argv[1])) {
    std::fprintf(stderr, "usage: fuzz_replay HARNESS CORPUS...; harnesses:");
    for (const auto& [name, t] : targets) std::fprintf(stderr, " %s", name.c_str());
    std::fprintf(stderr, "\n");
    return 2;
  }
  std::vector<std::string> files;
  for (int i = 2; i < argc; ++i) {
    std::filesystem::path p(argv[i]);
    if (std::filesystem::is_directory(p)) {
      for (const auto& e : std::filesystem::recursive_directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path().string());
    } else {
      files.push_back(p.string());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::fprintf(stderr, "fuzz_replay: no corpus files given\n");
    return 2;
  }
  auto target = targets.at(argv[1]);
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::string data((std::istreambuf_iterator<char>(in)), {});
    target(reinterpret_cast<const uint8_t*>(data.data()), data.size());
  }
  std::printf("%s: replayed %zu inputs, no crash\n", argv[1], files.size());
  return 0;
}
