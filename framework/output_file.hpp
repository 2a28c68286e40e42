// Output files that are complete or absent. A file is written to "<path>.tmp", every write is
// checked, and only a file whose flush and close succeeded is renamed to its final name; a
// failure (disk full, folder read-only, a file-size limit) throws RunError and removes the
// temporary, so a reader never finds a final-named partial file.
#pragma once

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "framework/temp_path.hpp"  // private_temp_path

namespace tidesurf {

class OutputFile {
 public:
  OutputFile() = default;
  explicit OutputFile(const std::string& path) { open(path); }
  ~OutputFile();  ///< removes the temporary if commit() was not reached
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void open(const std::string& path);  ///< throws RunError if the temporary cannot be created
  void write(const std::string& text);  ///< throws RunError on a short write
  /// Flush, close and rename into place; throws RunError (and removes the temporary) on failure.
  void commit();
  bool is_open() const { return file_ != nullptr; }
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(const std::string& what);
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
};

/// Rename `tmp` to `path`, or throw RunError naming both (and remove `tmp`).
void rename_into_place(const std::string& tmp, const std::string& path);

/// For writers that stream to an std::ofstream on "<path>.tmp": close it, check that every
/// write and the close succeeded, and rename into place; else remove the temporary and throw.
void commit_stream(std::ofstream& f, const std::string& path);

/// Names of files a scenario's outputs write, relative to the run folder, as declared by the
/// components; checked when the scenario is loaded. `owner` names the component for messages.
struct OutputName {
  std::string file;
  std::string owner;
};

/// Files the runner itself writes into every run folder.
const std::vector<std::string>& runner_files();

/// "" if `file` is a safe relative name inside the run folder, else why not.
std::string output_name_problem(const std::string& file);

}  // namespace tidesurf
