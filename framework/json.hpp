// JSON for the files tidesurf writes and reads back (manifest.json, result.json, summary.json,
// response.json): nlohmann::ordered_json (Debian nlohmann-json3-dev), so members keep the order
// they were written in and files read top-down as written.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace tidesurf {

using Json = nlohmann::ordered_json;

/// The text of a JSON file: two-space indent and a final newline. NaN and infinities become
/// null (JSON has neither); bytes that are not UTF-8 are replaced rather than thrown on.
std::string json_text(const Json& j);

/// A JSON file parsed; throws RunError naming the file when it is missing or not valid JSON.
Json read_json_file(const std::string& path);

/// A JSON file parsed, or null (Json()) when it is missing or not valid JSON: for files whose
/// absence or damage means "not done yet" (a unit's result.json, a case's manifest.json).
Json read_json_file_or_null(const std::string& path);

/// Write text to a file atomically (temporary file, then rename), so a reader never sees half.
void write_file_atomic(const std::string& path, const std::string& text);

}  // namespace tidesurf
