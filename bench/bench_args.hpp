// KEY=VALUE arguments of the bench tools (failure_angle, patch_validation): the tool gives its
// keys with their defaults; an unknown key or a value that is not a number is refused with the
// keys listed, exit status 2. A result is one row appended to the tool's CSV (out=FILE).
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

namespace tidesurf::bench {

using Args = std::map<std::string, std::string>;

inline Args parse_args(const char* tool, int argc, char** argv, Args a) {
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    const auto eq = s.find('=');
    if (eq == std::string::npos || !a.count(s.substr(0, eq))) {
      std::fprintf(stderr, "%s: bad argument '%s' (KEY=VALUE; keys:", tool, argv[i]);
      for (const auto& kv : a) std::fprintf(stderr, " %s", kv.first.c_str());
      std::fprintf(stderr, ")\n");
      std::exit(2);
    }
    a[s.substr(0, eq)] = s.substr(eq + 1);
  }
  return a;
}

inline double number(const char* tool, const Args& a, const std::string& key) {
  char* end = nullptr;
  const std::string& text = a.at(key);
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(v)) {
    std::fprintf(stderr, "%s: %s=%s is not a number\n", tool, key.c_str(), text.c_str());
    std::exit(2);
  }
  return v;
}

/// Appends `row` to the CSV at `path`, writing `header` first when the file is new.
inline void append_csv_row(const std::string& path, const std::string& header, const std::string& row) {
  const bool fresh = !std::filesystem::exists(path);
  std::ofstream o(path, std::ios::app);
  if (fresh) o << header;
  o << row;
}

}  // namespace tidesurf::bench
