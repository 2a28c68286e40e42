#include "framework/json.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "framework/errors.hpp"
#include "framework/output_file.hpp"

namespace tidesurf {

std::string json_text(const Json& j) {
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

namespace {
bool parse_file(const std::string& path, Json* out, std::string* why) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    *why = "cannot read it (missing or not readable)";
    return false;
  }
  std::stringstream s;
  s << f.rdbuf();
  try {
    *out = Json::parse(s.str());
  } catch (const Json::parse_error& e) {
    *why = std::string("not valid JSON: ") + e.what();
    return false;
  }
  return true;
}
}  // namespace

Json read_json_file(const std::string& path) {
  Json j;
  std::string why;
  if (!parse_file(path, &j, &why)) throw RunError(path + ": " + why);
  return j;
}

Json read_json_file_or_null(const std::string& path) {
  Json j;
  std::string why;
  return parse_file(path, &j, &why) ? j : Json();
}

void write_file_atomic(const std::string& path, const std::string& text) {
  std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw RunError("cannot write " + tmp + " (does the folder exist and is it writable?)");
    f << text;
    commit_stream(f, path);  // checks the close too: a full disk shows at the flush
  }
}

}  // namespace tidesurf
