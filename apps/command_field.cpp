// `tidesurf field SCENARIO --points P.csv [--out F.csv] [--frame body|input]`: the scenario's
// gravity field at arbitrary points, with the fixtures' sign convention (U > 0, a = grad U).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "apps/cli.hpp"
#include "components/body/body_channels.hpp"
#include "components/gravity/gravity_channels.hpp"
#include "framework/runner.hpp"

namespace tidesurf::cli {

namespace {

SourceLocation at_line(const std::string& file, int line) {
  SourceLocation loc;
  loc.file = file;
  loc.line = line;
  return loc;
}

std::vector<Vec3> read_points(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError(at_line("command line", 0), "cannot read points file '" + path + "'");
  std::string line;
  int n = 0;
  std::vector<Vec3> points;
  bool header_seen = false;
  while (std::getline(f, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {
      header_seen = true;
      if (line.rfind("x_m,y_m,z_m", 0) != 0)
        throw InputError(at_line(path, n), "the first line must be the header 'x_m,y_m,z_m' (metres), got '" + line + "'");
      continue;
    }
    std::stringstream ss(line);
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      std::string cell;
      if (!std::getline(ss, cell, ','))
        throw InputError(at_line(path, n), "expected three numbers x_m,y_m,z_m, got '" + line + "'");
      try {
        size_t used = 0;
        p[k] = std::stod(cell, &used);
      } catch (const std::exception&) {
        throw InputError(at_line(path, n), "'" + cell + "' is not a number");
      }
    }
    points.push_back(p);
  }
  if (points.empty()) throw InputError(at_line(path, n), "no points (expected rows of x_m,y_m,z_m)");
  return points;
}

}  // namespace

FieldAtPoints field_at_points(const std::string& scenario_path, LoadOptions load, const std::vector<Vec3>& points,
                              const std::string& frame) {
  if (frame != "body" && frame != "input")
    throw InputError(at_line("command line", 0), "--frame must be 'body' or 'input', got '" + frame + "'");
  load.out_dir.clear();
  load.quiet = true;
  // Find the gravity component, then build only it and what it needs.
  auto probe = Scenario::load(scenario_path, load);
  std::string gravity;
  for (const auto& n : probe->nodes)
    if (n.type.rfind("gravity.", 0) == 0) gravity = n.name;
  if (gravity.empty()) throw InputError(at_line(scenario_path, 0), "the scenario has no gravity.* component to evaluate");
  load.build_only = {gravity};
  load.out_dir = probe->context.out_dir;
  auto sc = Scenario::load(scenario_path, load);
  initialize_scenario(*sc);
  auto field = sc->bus.input(ChannelRef(channels::body_gravity_field), "field").value();
  auto body = sc->bus.input(ChannelRef(channels::body_model), "field").value();

  const Mat3& R = body->rotation_input_to_body;
  std::vector<Vec3> body_points = points;
  if (frame == "input")
    for (auto& p : body_points) p = body->input_to_body(p);
  FieldAtPoints result;
  result.values = field->evaluate(body_points);
  if (frame == "input")
    for (auto& v : result.values) v.acceleration = R.transpose() * v.acceleration;
  result.model = field->describe();
  return result;
}

int command_field(const std::vector<std::string>& argv) {
  Args a = parse_args(argv, {"points", "frame"}, {});
  if (a.positional.size() != 1 || a.option("points").empty())
    throw InputError(at_line("command line", 0),
                     "usage: tidesurf field SCENARIO.yaml --points P.csv [--out F.csv] [--frame body|input]");
  std::string frame = a.option("frame", "body");
  std::string out_file = a.load.out_dir;  // --out names the CSV here
  std::vector<Vec3> points = frame == "body" || frame == "input" ? read_points(a.option("points")) : std::vector<Vec3>{};
  FieldAtPoints field = field_at_points(a.positional[0], a.load, points, frame);

  std::ofstream file;
  if (!out_file.empty()) {
    file.open(out_file);
    if (!file) throw RunError("cannot write " + out_file);
  }
  std::ostream& out = out_file.empty() ? std::cout : file;
  out << "x_m,y_m,z_m,U_m2ps2,ax_mps2,ay_mps2,az_mps2\n";
  char buf[256];
  for (size_t i = 0; i < points.size(); ++i) {
    const Vec3& acc = field.values[i].acceleration;
    std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", points[i].x(), points[i].y(),
                  points[i].z(), field.values[i].potential, acc.x(), acc.y(), acc.z());
    out << buf;
  }
  if (!out_file.empty())
    std::cerr << "wrote " << out_file << " (" << points.size() << " points, " << field.model << ", " << frame
              << " frame)\n";
  return kOk;
}

}  // namespace tidesurf::cli
