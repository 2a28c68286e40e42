#include "components/output/plot_script.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace tidesurf {

namespace {
bool runs_ok(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()) == 0; }

std::string tail_of(const std::string& path, std::size_t lines) {
  std::ifstream f(path);
  std::vector<std::string> all;
  for (std::string l; std::getline(f, l);) all.push_back(l);
  std::string out;
  for (std::size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i) out += "\n    " + all[i];
  return out;
}
}  // namespace

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string find_plot_python(const std::string& preferred) {
  std::vector<std::string> candidates;
  if (!preferred.empty()) candidates.push_back(preferred);
  if (const char* env = std::getenv("TIDESURF_PYTHON")) candidates.push_back(env);
  candidates.push_back("python3");
  candidates.push_back("/usr/bin/python3");
  for (const auto& c : candidates)
    if (runs_ok(shell_quote(c) + " -c 'import matplotlib, numpy'")) return c;
  return "";
}

std::string plots_dir() {
  if (const char* dir = std::getenv("TIDESURF_PLOTS_DIR")) return dir;
  namespace fs = std::filesystem;
  // An installed tree (cmake --install): PREFIX/bin/tidesurf or PREFIX/lib/libtidesurf.so, the
  // scripts in PREFIX/share/tidesurf/scripts/plots. dladdr names the file this code was loaded
  // from (the library, or the program: then /proc/self/exe gives its full path).
  Dl_info info{};
  std::error_code ec;
  fs::path here;
  if (dladdr(reinterpret_cast<void*>(&plots_dir), &info) && info.dli_fname && *info.dli_fname)
    here = fs::canonical(info.dli_fname, ec);
  if (here.empty() || ec) here = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && !here.empty()) {
    const fs::path installed = here.parent_path().parent_path() / "share" / "tidesurf" / "scripts" / "plots";
    if (fs::is_directory(installed, ec)) return installed.string();
  }
  return (fs::path(TIDESURF_SOURCE_ROOT) / "scripts" / "plots").lexically_normal().string();
}

std::string run_plot_script(const std::string& script, const std::vector<std::string>& args, const std::string& log_file,
                            const std::string& python) {
  if (!std::filesystem::exists(script)) return "plot script " + script + " not found";
  const std::string py = find_plot_python(python);
  if (py.empty()) return "no python3 with matplotlib and numpy found (install python3-matplotlib)";
  std::string cmd = shell_quote(py) + " " + shell_quote(script);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  cmd += " >" + (log_file.empty() ? std::string("/dev/null") : shell_quote(log_file)) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc == 0) return "";
  std::string why = "plot script " + script + " failed (exit " + std::to_string(rc) + ")";
  if (!log_file.empty()) why += ", see " + log_file + ":" + tail_of(log_file, 5);
  return why;
}

}  // namespace tidesurf
