// tidesurf._core: the command line's work (apps/cli.hpp: run_file, find_type, field_at_points)
// for Python, in this process. The package around it (python/tidesurf/) reads the run folder
// into numpy arrays; this file only converts arguments, results and errors.
//
// Errors: tidesurf.InputError (a ValueError; exit 2 at the command line) and tidesurf.RunError
// (a RuntimeError; exit 1) carry the message the command line prints after "tidesurf: error: "
// or "tidesurf: run failed: ", and for InputError its place as attributes file, line, column, key.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <iostream>
#include <optional>

#include "apps/cli.hpp"
#include "components/output/plot_script.hpp"
#include "framework/errors.hpp"
#include "framework/registry.hpp"
#include "framework/units.hpp"

namespace py = pybind11;
using namespace tidesurf;

namespace {

// Created once at import; never freed (the interpreter owns them until it exits).
PyObject* g_input_error = nullptr;
PyObject* g_run_error = nullptr;

void raise_input_error(const std::string& message, const SourceLocation& where) {
  py::object exc = py::reinterpret_borrow<py::object>(g_input_error)(message);
  exc.attr("file") = where.file;
  exc.attr("line") = where.line;
  exc.attr("column") = where.column;
  exc.attr("key") = where.key;
  PyErr_SetObject(g_input_error, exc.ptr());
}

/// The same classification as the command line's (apps/cli_main.cpp run_command).
void translate(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const InputError& e) {
    raise_input_error(e.what(), e.where());
  } catch (const YAML::Exception& e) {
    SourceLocation where;
    where.line = e.mark.line + 1;
    raise_input_error("line " + std::to_string(e.mark.line + 1) + ": " + e.msg, where);
  } catch (const RunError& e) {
    PyErr_SetString(g_run_error, e.what());
  } catch (const py::error_already_set&) {
    throw;  // a Python error raised inside a call: leave it as it is
  } catch (const py::builtin_exception&) {
    throw;
  } catch (const std::exception& e) {
    PyErr_SetString(g_run_error, e.what());
  }
}

LoadOptions load_options(const std::optional<std::string>& out, const std::vector<std::string>& overrides, bool quiet) {
  LoadOptions load;
  load.overrides = overrides;
  if (out) load.out_dir = *out;
  load.quiet = quiet;
  return load;
}

py::dict run(const std::string& scenario, const std::optional<std::string>& out,
             const std::vector<std::string>& overrides, bool fresh, bool quiet) {
  cli::RunOutcome outcome;
  {
    // Components run OpenMP threads and never call back into Python.
    py::gil_scoped_release release;
    auto to_stderr = [](const std::string& line) { std::cerr << line << "\n"; };
    outcome = cli::run_file(scenario, load_options(out, overrides, quiet), fresh, to_stderr);
  }
  py::dict d;
  d["out_dir"] = outcome.out_dir;
  d["sweep"] = outcome.sweep;
  d["wall_s"] = outcome.report.wall_s;
  d["summary_lines"] = outcome.report.summary;
  py::dict values;
  for (const auto& [k, v] : outcome.report.values) values[py::str(k)] = v;
  d["values"] = values;
  return d;
}

py::object number_or_none(double v) { return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none()); }

/// One declaration as data: the fields `tidesurf describe TYPE` prints, plus the bounds as
/// numbers in the declared unit.
py::dict parameter(const ParamSpec& s) {
  py::dict d;
  d["key"] = s.key;
  d["type"] = to_string(s.type);
  d["unit"] = s.unit;
  d["default"] = s.required() || s.default_text.empty() ? py::object(py::none()) : py::object(py::str(s.default_text));
  d["required"] = s.required();
  d["optional"] = s.optional;
  d["range"] = s.range_text();
  const double f = s.type == ParamType::Integer || s.unit.empty() ? 1.0 : parse_unit(s.unit).factor;
  d["min"] = number_or_none(s.min / f);
  d["max"] = number_or_none(s.max / f);
  d["min_exclusive"] = s.min_exclusive;
  d["max_exclusive"] = s.max_exclusive;
  d["choices"] = s.choices;
  d["text"] = s.description;
  return d;
}

py::list ports(const std::vector<Port>& list) {
  py::list out;
  for (const auto& p : list) {
    py::dict d;
    d["channel"] = p.channel;
    d["type"] = p.type.name();
    d["unit"] = p.unit;
    d["text"] = p.description;
    d["optional"] = p.optional;
    out.append(d);
  }
  return out;
}

py::dict component(const std::string& type) {
  const ComponentInfo& info = cli::find_type(type);
  py::dict d;
  d["type"] = info.type;
  d["summary"] = info.summary;
  d["description"] = info.description;
  py::list params;
  for (const auto& s : info.parameters.specs()) params.append(parameter(s));
  d["parameters"] = params;
  d["inputs"] = ports(info.inputs);
  d["outputs"] = ports(info.outputs);
  return d;
}

py::dict types() {
  py::dict d;
  for (const ComponentInfo* info : Registry::instance().all()) d[py::str(info->type)] = info->summary;
  return d;
}

py::dict field(const std::string& scenario, py::array_t<double, py::array::c_style | py::array::forcecast> points,
               const std::string& frame, const std::vector<std::string>& overrides) {
  if (points.ndim() != 2 || points.shape(1) != 3)
    throw py::value_error("points must be an (N, 3) array of x, y, z in metres");
  const auto n = static_cast<size_t>(points.shape(0));
  std::vector<Vec3> p(n);
  auto r = points.unchecked<2>();
  for (size_t i = 0; i < n; ++i) p[i] = Vec3(r(i, 0), r(i, 1), r(i, 2));
  cli::FieldAtPoints result;
  {
    py::gil_scoped_release release;
    result = cli::field_at_points(scenario, load_options(std::nullopt, overrides, true), p, frame);
  }
  py::array_t<double> potential(n), laplacian(n), acceleration({n, size_t{3}});
  auto u = potential.mutable_unchecked<1>();
  auto l = laplacian.mutable_unchecked<1>();
  auto a = acceleration.mutable_unchecked<2>();
  for (size_t i = 0; i < n; ++i) {
    u(i) = result.values[i].potential;
    l(i) = result.values[i].laplacian;
    for (int k = 0; k < 3; ++k) a(i, k) = result.values[i].acceleration[k];
  }
  py::dict d;
  d["potential"] = potential;
  d["acceleration"] = acceleration;
  d["laplacian"] = laplacian;
  d["model"] = result.model;
  d["frame"] = frame;
  return d;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "tidesurf's command line in Python (use the tidesurf package, not this module)";
  g_input_error = PyErr_NewExceptionWithDoc(
      "tidesurf.InputError",
      "Bad input (exit 2 at the command line): the message names file, line and key; also as attributes.",
      PyExc_ValueError, nullptr);
  g_run_error = PyErr_NewExceptionWithDoc("tidesurf.RunError", "A failure while running (exit 1 at the command line).",
                                          PyExc_RuntimeError, nullptr);
  m.add_object("InputError", py::handle(g_input_error));
  m.add_object("RunError", py::handle(g_run_error));
  py::register_exception_translator(translate);

  m.def("run", &run, py::arg("scenario"), py::arg("out") = std::nullopt, py::arg("overrides") = std::vector<std::string>{},
        py::arg("fresh") = false, py::arg("quiet") = true);
  m.def("component", &component, py::arg("type"));
  m.def("types", &types);
  m.def("field", &field, py::arg("scenario"), py::arg("points"), py::arg("frame") = "body",
        py::arg("overrides") = std::vector<std::string>{});
  m.def("version", &version_string);
  m.def("plots_dir", &plots_dir);
}
