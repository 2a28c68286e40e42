#include "framework/yaml_guard.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "framework/errors.hpp"

namespace tidesurf {

const YamlLimits& scenario_yaml_limits() {
  static const YamlLimits limits;
  return limits;
}

const YamlLimits& override_yaml_limits() {
  static const YamlLimits limits = [] {
    YamlLimits l;
    l.max_bytes = 64u << 10;
    l.max_nodes = 10000;
    return l;
  }();
  return limits;
}

namespace {

// A block-indented document nests at most one level per column; yaml-cpp's recursion is shallow
// enough per level that this many columns cannot exhaust the stack.
constexpr int kMaxIndent = 1000;

SourceLocation at(const std::string& file, int line, int column) {
  SourceLocation loc;
  loc.file = file;
  loc.line = line;
  loc.column = column;
  return loc;
}

std::string limits_text(const YamlLimits& l) {
  return "(limits: " + std::to_string(l.max_bytes) + " bytes, " + std::to_string(l.max_nodes) + " nodes with aliases "
         "expanded, " + std::to_string(l.max_depth) + " levels)";
}

struct TreeWalk {
  const std::string& file;
  const YamlLimits& limits;
  std::size_t nodes = 0;

  SourceLocation where(const YAML::Node& n) const {
    YAML::Mark m = n.Mark();
    if (m.is_null() || m.line < 0) return at(file, 0, 0);
    return at(file, m.line + 1, m.column + 1);
  }

  void visit(const YAML::Node& n, int depth) {
    if (++nodes > limits.max_nodes)
      throw InputError(where(n), "the YAML expands to more than " + std::to_string(limits.max_nodes) +
                                     " values; nested aliases (*name) repeat their anchor's content each time "
                                     "they appear; write the values out or use fewer aliases " + limits_text(limits));
    if (depth > limits.max_depth)
      throw InputError(where(n), "the YAML nests deeper than " + std::to_string(limits.max_depth) +
                                     " levels; an anchor that contains its own alias (&a [*a]) nests without end " +
                                     limits_text(limits));
    if (n.IsSequence()) {
      for (const auto& item : n) visit(item, depth + 1);
    } else if (n.IsMap()) {
      std::map<std::string, YAML::Node> seen;
      for (auto it = n.begin(); it != n.end(); ++it) {
        visit(it->first, depth + 1);
        if (it->first.IsScalar()) {
          auto [prev, fresh] = seen.emplace(it->first.Scalar(), it->first);
          if (!fresh) {
            SourceLocation second = where(it->first);
            SourceLocation first = where(prev->second);
            second.key = it->first.Scalar();
            throw InputError(second, "duplicate key '" + it->first.Scalar() + "': it is also at line " +
                                         std::to_string(first.line) +
                                         "; YAML keeps one of the two silently, so remove or rename one");
          }
        }
        visit(it->second, depth + 1);
      }
    }
  }
};

}  // namespace

void check_yaml_text(const std::string& text, const std::string& label, const YamlLimits& limits) {
  if (text.size() > limits.max_bytes)
    throw InputError(at(label, 0, 0), "the YAML is " + std::to_string(text.size()) + " bytes, more than the " +
                                          std::to_string(limits.max_bytes) + " a scenario may have");
  int depth = 0, line = 1, column = 0;
  char quote = 0;
  bool comment = false, line_start = true;
  int indent = 0;
  char prev = '\n';  // the last character that was not a space, on this line
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    ++column;
    // YAML 1.2 allows no C0 control character but tab, LF and CR; yaml-cpp would drop a NUL
    // and read the rest of the value as if it were not there.
    const auto byte = static_cast<unsigned char>(c);
    if ((byte < 0x20 && c != '\t' && c != '\n' && c != '\r') || byte == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02X", byte);
      throw InputError(at(label, line, column), std::string("the YAML contains the control character ") + code +
                                                    (byte == 0 ? " (NUL)" : "") +
                                                    "; a scenario is plain text: remove it (YAML allows tab, "
                                                    "line feed and carriage return only)");
    }
    if (c == '\n') {
      ++line;
      column = 0;
      comment = false;
      line_start = true;
      indent = 0;
      prev = '\n';
      if (quote == 0) continue;
    }
    if (comment) continue;
    if (line_start) {
      if (c == ' ') {
        if (++indent > kMaxIndent)
          throw InputError(at(label, line, column), "the YAML is indented more than " + std::to_string(kMaxIndent) +
                                                        " columns on this line");
        continue;
      }
      line_start = false;
    }
    if (quote) {
      if (c == quote) {
        quote = 0;
        prev = c;
      }
      continue;
    }
    // A quote opens a quoted scalar only where a scalar starts (an apostrophe inside plain
    // text, as in "Earth's", does not).
    bool scalar_start = prev == '\n' || prev == ':' || prev == '[' || prev == '{' || prev == ',' || prev == '-' ||
                        prev == '?';
    if (c != ' ' && c != '\t') prev = c;
    if ((c == '"' || c == '\'') && scalar_start) {
      quote = c;
    } else if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\n')) {
      comment = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limits.max_depth)
        throw InputError(at(label, line, column), "the YAML nests brackets deeper than " +
                                                      std::to_string(limits.max_depth) + " levels " + limits_text(limits));
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

void check_yaml_tree(const YAML::Node& root, const std::string& file, const YamlLimits& limits) {
  TreeWalk walk{file, limits};
  walk.visit(root, 0);
}

std::string read_scenario_text(const std::string& path) {
  if (std::filesystem::is_directory(path))
    throw InputError("'" + path + "' is a folder; give the scenario's .yaml file (e.g. scenarios/apophis_2029_quick.yaml)");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError("cannot read scenario file '" + path + "': no such file or not readable");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

YAML::Node parse_scenario_yaml(const std::string& text, const std::string& label) {
  check_yaml_text(text, label, scenario_yaml_limits());
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(at(label, e.mark.line + 1, e.mark.column + 1), "malformed YAML: " + e.msg);
  }
  check_yaml_tree(root, label, scenario_yaml_limits());
  return root;
}

}  // namespace tidesurf
