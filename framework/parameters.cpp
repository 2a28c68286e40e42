#include "framework/parameters.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "framework/time_scales.hpp"
#include "framework/units.hpp"

namespace tidesurf {

std::string to_string(ParamType t) {
  switch (t) {
    case ParamType::Real: return "real";
    case ParamType::Integer: return "integer";
    case ParamType::Boolean: return "boolean";
    case ParamType::String: return "string";
    case ParamType::Choice: return "choice";
    case ParamType::Path: return "path";
    case ParamType::Epoch: return "epoch";
    case ParamType::RealList: return "list of reals";
    case ParamType::StringList: return "list of strings";
  }
  return "?";
}

namespace {
double unit_factor(const std::string& unit) { return parse_unit(unit).factor; }
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
}  // namespace

ParamSpec& ParamSpec::range(double lo, double hi) {
  double f = type == ParamType::Integer ? 1.0 : unit_factor(unit);
  min = lo * f;
  max = hi * f;
  return *this;
}
ParamSpec& ParamSpec::above(double lo) {
  min = lo * (type == ParamType::Integer ? 1.0 : unit_factor(unit));
  min_exclusive = true;
  return *this;
}
ParamSpec& ParamSpec::at_least(double lo) {
  min = lo * (type == ParamType::Integer ? 1.0 : unit_factor(unit));
  return *this;
}
ParamSpec& ParamSpec::at_most(double hi) {
  max = hi * (type == ParamType::Integer ? 1.0 : unit_factor(unit));
  return *this;
}
ParamSpec& ParamSpec::size(int n) {
  list_size = n;
  return *this;
}
ParamSpec& ParamSpec::existing() {
  must_exist = true;
  return *this;
}
ParamSpec& ParamSpec::optional_value() {
  optional = true;
  return *this;
}

std::string ParamSpec::range_text() const {
  if (!choices.empty()) return "one of: " + join(choices, ", ");
  bool lo = std::isfinite(min), hi = std::isfinite(max);
  if (!lo && !hi) return "";
  double f = (type == ParamType::Integer) ? 1.0 : unit_factor(unit);
  std::string out = lo ? (min_exclusive ? "(" : "[") + num(min / f) : "(-inf";
  out += ", ";
  out += hi ? num(max / f) + (max_exclusive ? ")" : "]") : "inf)";
  if (type != ParamType::Integer && unit != "1") out += " " + unit;
  return out;
}

ParamSpec& ParameterSet::add(ParamSpec spec) {
  specs_.push_back(std::move(spec));
  return specs_.back();
}
ParamSpec& ParameterSet::real(const std::string& key, const std::string& unit, const std::string& def,
                              const std::string& text) {
  ParamSpec s;
  s.key = key;
  s.type = ParamType::Real;
  s.unit = unit;
  s.default_text = def;
  s.description = text;
  return add(s);
}
ParamSpec& ParameterSet::integer(const std::string& key, const std::string& def, const std::string& text) {
  ParamSpec s;
  s.key = key;
  s.type = ParamType::Integer;
  s.default_text = def;
  s.description = text;
  return add(s);
}
ParamSpec& ParameterSet::boolean(const std::string& key, const std::string& def, const std::string& text) {
  ParamSpec s;
  s.key = key;
  s.type = ParamType::Boolean;
  s.default_text = def;
  s.description = text;
  return add(s);
}
ParamSpec& ParameterSet::string(const std::string& key, const std::string& def, const std::string& text) {
  ParamSpec s;
  s.key = key;
  s.type = ParamType::String;
  s.default_text = def;
  s.description = text;
  return add(s);
}
ParamSpec& ParameterSet::choice(const std::string& key, std::vector<std::string> choices, const std::string& def,
                                const std::string& text) {
  ParamSpec s;
  s.key = key;
  s.type = ParamType::Choice;
  s.choices = std::move(choices);
  s.default_text = def;
  s.description = text;
  return add(s);
}
ParamSpec& ParameterSet::path(const std::string& key, const std::string& def, const std::string& text) {
  ParamSpec s;
  s.key = key;
  s.type = ParamType::Path;
  s.default_text = def;
  s.description = text;
  return add(s);
}
ParamSpec& ParameterSet::epoch(const std::string& key, const std::string& def, const std::string& text) {
  ParamSpec s;
  s.key = key;
  s.type = ParamType::Epoch;
  s.default_text = def;
  s.description = text;
  return add(s);
}
ParamSpec& ParameterSet::reals(const std::string& key, const std::string& unit, const std::string& def,
                               const std::string& text) {
  ParamSpec s;
  s.key = key;
  s.type = ParamType::RealList;
  s.unit = unit;
  s.default_text = def;
  s.description = text;
  return add(s);
}
ParamSpec& ParameterSet::strings(const std::string& key, const std::string& def, const std::string& text) {
  ParamSpec s;
  s.key = key;
  s.type = ParamType::StringList;
  s.default_text = def;
  s.description = text;
  return add(s);
}

const ParamSpec* ParameterSet::find(const std::string& key) const {
  for (const auto& s : specs_)
    if (s.key == key) return &s;
  return nullptr;
}

// ---------------------------------------------------------------------------------------------

const ParamValue& Parameters::get(const std::string& key) const {
  auto it = values.find(key);
  if (it == values.end())
    throw InputError(component_location, "internal: parameter '" + key + "' was read but never declared or set");
  return it->second;
}

template <class T>
static const T& typed(const ParamValue& v, const std::string& key) {
  if (auto p = std::get_if<T>(&v.value)) return *p;
  throw InputError(v.where, "internal: parameter '" + key + "' read with the wrong type");
}

double Parameters::real(const std::string& key) const { return typed<double>(get(key), key); }
long Parameters::integer(const std::string& key) const { return typed<long>(get(key), key); }
bool Parameters::boolean(const std::string& key) const { return typed<bool>(get(key), key); }
const std::string& Parameters::string(const std::string& key) const { return typed<std::string>(get(key), key); }
double Parameters::epoch(const std::string& key) const { return typed<double>(get(key), key); }
const std::vector<double>& Parameters::reals(const std::string& key) const {
  return typed<std::vector<double>>(get(key), key);
}
const std::vector<std::string>& Parameters::strings(const std::string& key) const {
  return typed<std::vector<std::string>>(get(key), key);
}
bool Parameters::has(const std::string& key) const { return values.count(key) > 0; }
bool Parameters::given(const std::string& key) const {
  auto it = values.find(key);
  return it != values.end() && !it->second.from_default;
}
SourceLocation Parameters::where(const std::string& key) const {
  auto it = values.find(key);
  if (it != values.end() && !it->second.from_default) return it->second.where;
  SourceLocation loc = component_location;
  loc.key = component_location.key.empty() ? key : component_location.key + "." + key;
  return loc;
}
void Parameters::fail(const std::string& key, const std::string& message) const {
  throw InputError(where(key), message);
}

std::vector<std::pair<std::string, std::string>> Parameters::resolved() const {
  std::vector<std::pair<std::string, std::string>> out;
  if (!set) return out;
  for (const auto& spec : set->specs()) {
    auto it = values.find(spec.key);
    if (it == values.end()) continue;
    const auto& v = it->second.value;
    std::string text;
    if (auto d = std::get_if<double>(&v)) {
      text = spec.type == ParamType::Epoch ? format_epoch_tdb(*d) : format_quantity(*d, spec.unit);
    } else if (auto l = std::get_if<long>(&v)) {
      text = std::to_string(*l);
    } else if (auto b = std::get_if<bool>(&v)) {
      text = *b ? "true" : "false";
    } else if (auto s = std::get_if<std::string>(&v)) {
      text = *s;
    } else if (auto dl = std::get_if<std::vector<double>>(&v)) {
      text = "[";
      for (size_t i = 0; i < dl->size(); ++i) text += (i ? ", " : "") + format_quantity((*dl)[i], spec.unit);
      text += "]";
    } else if (auto sl = std::get_if<std::vector<std::string>>(&v)) {
      text = "[" + join(*sl) + "]";
    }
    out.emplace_back(spec.key, text);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------

SourceLocation location_of(const YAML::Node& node, const std::string& file, const std::string& key) {
  SourceLocation loc;
  loc.key = key;
  YAML::Mark m = node.Mark();
  if (m.is_null() || m.line < 0) {
    loc.file = "--set";
  } else {
    loc.file = file;
    loc.line = m.line + 1;
    loc.column = m.column + 1;
  }
  return loc;
}

namespace {

/// "a length", "an angle": the article for a dimension's name in a message.
std::string article(const std::string& noun) {
  const bool vowel = !noun.empty() && std::string("aeiou").find(noun[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + noun;
}

struct Context {
  const std::string& file;
  const std::string& base_dir;
};

std::string scalar_text(const YAML::Node& node, const SourceLocation& where, const ParamSpec& spec) {
  if (!node.IsScalar())
    throw InputError(where, "expected a single value (" + to_string(spec.type) + "), got a " +
                                (node.IsSequence() ? std::string("list") : std::string("map")));
  return node.Scalar();
}

void check_range(double si, const ParamSpec& spec, const SourceLocation& where, const std::string& shown) {
  bool low = spec.min_exclusive ? !(si > spec.min) : !(si >= spec.min);
  bool high = spec.max_exclusive ? !(si < spec.max) : !(si <= spec.max);
  if (low || high) throw InputError(where, "value " + shown + " is out of range; valid: " + spec.range_text());
}

double parse_real(const std::string& text, const ParamSpec& spec, const SourceLocation& where) {
  Quantity q;
  try {
    q = parse_quantity(text);
  } catch (const std::invalid_argument& e) {
    throw InputError(where, std::string(e.what()));
  }
  Unit expected = parse_unit(spec.unit);
  if (!q.had_unit && !expected.dim.dimensionless())
    throw InputError(where, "'" + text + "' has no unit; " + spec.key + " is " + article(expected.dim.str()) +
                                ", e.g. '" + text + " " + spec.unit + "'");
  if (q.had_unit && q.dim != expected.dim)
    throw InputError(where, "'" + text + "' is " + article(q.dim.str()) + " but " + spec.key + " needs " +
                                article(expected.dim.str()) + " (e.g. in " + spec.unit + ")");
  // A bare number for a dimensionless parameter is taken as is; so is "1".
  check_range(q.si, spec, where, "'" + text + "'");
  return q.si;
}

ParamValue parse_value(const YAML::Node& node, const ParamSpec& spec, const SourceLocation& where,
                       const Context& ctx) {
  ParamValue out;
  out.where = where;
  switch (spec.type) {
    case ParamType::Real: {
      std::string t = scalar_text(node, where, spec);
      out.text = t;
      out.value = parse_real(t, spec, where);
      break;
    }
    case ParamType::Integer: {
      std::string t = scalar_text(node, where, spec);
      out.text = t;
      char* end = nullptr;
      double d = std::strtod(t.c_str(), &end);
      if (end == t.c_str() || *end != '\0' || d != std::floor(d) || std::fabs(d) > 9e15)
        throw InputError(where, "'" + t + "' is not a whole number");
      check_range(d, spec, where, t);
      out.value = static_cast<long>(d);
      break;
    }
    case ParamType::Boolean: {
      std::string t = scalar_text(node, where, spec);
      out.text = t;
      if (t == "true" || t == "yes" || t == "on") out.value = true;
      else if (t == "false" || t == "no" || t == "off") out.value = false;
      else throw InputError(where, "'" + t + "' is not a boolean; valid: true or false");
      break;
    }
    case ParamType::String: {
      std::string t = scalar_text(node, where, spec);
      out.text = t;
      out.value = t;
      break;
    }
    case ParamType::Choice: {
      std::string t = scalar_text(node, where, spec);
      out.text = t;
      bool ok = false;
      for (const auto& c : spec.choices) ok = ok || c == t;
      if (!ok) {
        std::string hint = closest_match(t, spec.choices);
        throw InputError(where, "'" + t + "' is not valid" + (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
                                    " valid: " + join(spec.choices));
      }
      out.value = t;
      break;
    }
    case ParamType::Path: {
      std::string t = scalar_text(node, where, spec);
      out.text = t;
      std::filesystem::path p(t);
      if (p.is_relative()) p = std::filesystem::path(ctx.base_dir) / p;
      p = p.lexically_normal();
      if (spec.must_exist && !std::filesystem::exists(p))
        throw InputError(where, "file not found: " + p.string() + " ('" + t +
                                    "', relative paths resolve against the scenario's folder " + ctx.base_dir + ")");
      out.value = p.string();
      break;
    }
    case ParamType::Epoch: {
      std::string t = scalar_text(node, where, spec);
      out.text = t;
      try {
        out.value = parse_epoch(t);
      } catch (const std::invalid_argument& e) {
        throw InputError(where, e.what());
      }
      break;
    }
    case ParamType::RealList: {
      std::vector<double> list;
      if (!node.IsSequence()) throw InputError(where, "expected a list like [1, 2, 3] (" + spec.unit + ")");
      for (size_t i = 0; i < node.size(); ++i) {
        SourceLocation w = location_of(node[i], ctx.file, where.key + "[" + std::to_string(i) + "]");
        list.push_back(parse_real(scalar_text(node[i], w, spec), spec, w));
      }
      if (spec.list_size >= 0 && static_cast<int>(list.size()) != spec.list_size)
        throw InputError(where, "expected " + std::to_string(spec.list_size) + " values, got " +
                                    std::to_string(list.size()));
      out.text = "list";
      out.value = list;
      break;
    }
    case ParamType::StringList: {
      std::vector<std::string> list;
      if (node.IsScalar()) {
        list.push_back(node.Scalar());
      } else if (node.IsSequence()) {
        for (size_t i = 0; i < node.size(); ++i) {
          SourceLocation w = location_of(node[i], ctx.file, where.key + "[" + std::to_string(i) + "]");
          list.push_back(scalar_text(node[i], w, spec));
        }
      } else {
        throw InputError(where, "expected a list of names like [a, b]");
      }
      out.text = "list";
      out.value = list;
      break;
    }
  }
  return out;
}

// Keys of the declarations directly under `prefix` (first dotted segment), for hints.
std::vector<std::string> keys_under(const ParameterSet& set, const std::string& prefix) {
  std::set<std::string> keys;
  for (const auto& s : set.specs()) {
    if (!prefix.empty() && s.key.rfind(prefix + ".", 0) != 0) continue;
    std::string rest = prefix.empty() ? s.key : s.key.substr(prefix.size() + 1);
    keys.insert(rest.substr(0, rest.find('.')));
  }
  return {keys.begin(), keys.end()};
}

void walk(const ParameterSet& set, const YAML::Node& map, const std::string& local_prefix,
          const std::string& scenario_prefix, const std::vector<std::string>& reserved, const Context& ctx,
          Parameters& out) {
  std::vector<std::string> valid = keys_under(set, local_prefix);
  for (auto it = map.begin(); it != map.end(); ++it) {
    std::string k = it->first.as<std::string>();
    if (local_prefix.empty()) {
      bool skip = false;
      for (const auto& r : reserved) skip = skip || r == k;
      if (skip) continue;
    }
    std::string local = local_prefix.empty() ? k : local_prefix + "." + k;
    std::string full = scenario_prefix.empty() ? local : scenario_prefix + "." + local;
    // A value from --set has no file position (its key keeps the file's): report "--set".
    SourceLocation where = location_of(it->second.Mark().is_null() ? it->second : it->first, ctx.file, full);
    if (const ParamSpec* spec = set.find(local)) {
      ParamValue v = parse_value(it->second, *spec, where, ctx);
      v.from_default = false;
      out.values[local] = std::move(v);
      continue;
    }
    bool is_group = false;
    for (const auto& s : set.specs()) is_group = is_group || s.key.rfind(local + ".", 0) == 0;
    if (is_group) {
      if (!it->second.IsMap()) throw InputError(where, "expected a map with keys: " + join(keys_under(set, local)));
      walk(set, it->second, local, scenario_prefix, reserved, ctx, out);
      continue;
    }
    std::vector<std::string> hints = valid;
    if (local_prefix.empty()) hints.insert(hints.end(), reserved.begin(), reserved.end());
    std::string hint = closest_match(k, hints);
    throw InputError(where, "unknown key '" + k + "'" + (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
                                " valid keys here: " + (valid.empty() ? std::string("(none)") : join(valid)));
  }
}

}  // namespace

Parameters validate_parameters(const ParameterSet& set, const YAML::Node& map, const std::string& file,
                               const std::string& prefix, const std::string& base_dir,
                               const std::vector<std::string>& reserved) {
  Parameters out;
  out.set = &set;
  out.component_location = location_of(map, file, prefix);
  Context ctx{file, base_dir};
  if (map && !map.IsNull()) {
    if (!map.IsMap()) throw InputError(out.component_location, "expected a map of parameters");
    walk(set, map, "", prefix, reserved, ctx, out);
  }
  for (const auto& spec : set.specs()) {
    if (out.values.count(spec.key)) continue;
    if (spec.required()) {
      SourceLocation where = out.component_location;
      throw InputError(where, "missing required key '" + spec.key + "' (" + spec.description + ")");
    }
    if (spec.default_text.empty()) continue;  // optional, absent
    SourceLocation where = out.component_location;
    where.key = prefix + "." + spec.key + " (default)";
    YAML::Node def = YAML::Load(spec.default_text);
    ParamValue v = parse_value(def, spec, where, ctx);
    v.from_default = true;
    v.text = spec.default_text;
    out.values[spec.key] = std::move(v);
  }
  return out;
}

}  // namespace tidesurf
