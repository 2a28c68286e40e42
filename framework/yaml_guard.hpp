// Limits on what a YAML document may cost before tidesurf reads a value from it. yaml-cpp
// expands nothing itself, but an alias (*name) shares its anchor's node, so a few hundred bytes
// of nested aliases ("billion laughs") are a tree of 10^9 nodes to whoever walks it, and an
// anchor that contains its own alias is a cycle. Every walk of a scenario goes through these
// checks first, so a walk is bounded by the limits below.
#pragma once

#include <cstddef>
#include <string>

namespace YAML {
class Node;
}

namespace tidesurf {

struct YamlLimits {
  std::size_t max_bytes = 4u << 20;   ///< a scenario file is a few kB; 4 MiB is generous
  std::size_t max_nodes = 200000;     ///< nodes after expanding aliases
  int max_depth = 64;                 ///< nesting levels (a scenario needs fewer than 10)
};

/// The limits for a scenario file; a `--set` value or a sweep case's value gets the same depth
/// and a smaller size (it is one value).
const YamlLimits& scenario_yaml_limits();
const YamlLimits& override_yaml_limits();

/// Refuse text over max_bytes, or nested deeper than max_depth in flow brackets ([[[...]]]),
/// before the parser sees it (yaml-cpp 0.7 recurses once per level and has no depth limit).
/// `label` names the source ("scenario.yaml", "--set a.b").
void check_yaml_text(const std::string& text, const std::string& label, const YamlLimits& limits);

/// Walk the parsed tree with aliases expanded, refusing more than max_nodes or deeper than
/// max_depth (a self-referencing alias is infinitely deep), and duplicate map keys (yaml-cpp
/// keeps both and a lookup silently finds one), naming both lines. `file` labels the positions.
void check_yaml_tree(const YAML::Node& root, const std::string& file, const YamlLimits& limits);

/// The text of the scenario file at `path`; InputError naming a folder or an unreadable file.
std::string read_scenario_text(const std::string& path);

/// `text` parsed as a scenario document within scenario_yaml_limits(), both checks included;
/// malformed YAML is an InputError at its line and column in `label`.
YAML::Node parse_scenario_yaml(const std::string& text, const std::string& label);

}  // namespace tidesurf
