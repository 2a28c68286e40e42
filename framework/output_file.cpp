#include "framework/output_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "framework/errors.hpp"

namespace tidesurf {

OutputFile::~OutputFile() {
  if (file_) std::fclose(file_);
  if (!tmp_.empty()) std::remove(tmp_.c_str());
}

void OutputFile::open(const std::string& path) {
  path_ = path;
  tmp_ = path + ".tmp";
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (!file_) {
    std::string why = std::strerror(errno);
    tmp_.clear();
    throw RunError("cannot write " + path + ": " + why + " (is the output folder writable?)");
  }
}

void OutputFile::fail(const std::string& what) {
  std::string why = std::strerror(errno);
  if (file_) std::fclose(file_);
  file_ = nullptr;
  std::remove(tmp_.c_str());
  tmp_.clear();
  throw RunError(what + " " + path_ + ": " + why + " (disk full or a file-size limit?); the file was not written");
}

void OutputFile::write(const std::string& text) {
  if (!file_) throw RunError("internal: write to " + path_ + " that is not open");
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail("write failed on");
}

void OutputFile::commit() {
  if (!file_) throw RunError("internal: commit of " + path_ + " that is not open");
  if (std::fflush(file_) != 0 || std::ferror(file_)) fail("write failed on");
  std::FILE* f = file_;
  file_ = nullptr;
  if (std::fclose(f) != 0) {
    file_ = nullptr;
    fail("write failed on");
  }
  std::string tmp = tmp_;
  tmp_.clear();
  rename_into_place(tmp, path_);
}

void rename_into_place(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw RunError("cannot rename " + tmp + " to " + path + ": " + ec.message());
  }
}

void commit_stream(std::ofstream& f, const std::string& path) {
  const std::string tmp = path + ".tmp";
  f.close();  // flushes: a full disk shows here, not at the last <<
  if (!f) {
    std::remove(tmp.c_str());
    throw RunError("write failed on " + path + " (disk full or a file-size limit?); the file was not written");
  }
  rename_into_place(tmp, path);
}

const std::vector<std::string>& runner_files() {
  static const std::vector<std::string> files = {"manifest.json", "values.csv", "cases.csv", ".lock"};
  return files;
}

std::string output_name_problem(const std::string& file) {
  if (file.empty()) return "an output file needs a name";
  std::filesystem::path p(file);
  if (p.is_absolute()) return "'" + file + "' is an absolute path; outputs are written inside the run folder (--out)";
  for (const auto& part : p)
    if (part == "..") return "'" + file + "' leaves the run folder ('..'); give a name inside it";
  std::string norm = p.lexically_normal().generic_string();
  if (norm == "." || norm.empty() || norm.back() == '/') return "'" + file + "' names a folder, not a file";
  return "";
}

}  // namespace tidesurf
