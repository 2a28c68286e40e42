#include "components/output/csv_writer.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "framework/units.hpp"

#include "framework/registry.hpp"

namespace tidesurf {

ComponentInfo CsvWriter::info() {
  ComponentInfo i;
  i.type = "output.csv";
  i.summary = "Writes chosen channels at every sync time to DIR/<file> (first column t_s, seconds from the epoch).";
  i.description =
      "Columns are named by the producing port (x_m, y_m, z_m for earth.position) unless `columns` renames "
      "them. Scalar, Vec3 and Quaternion (q0 scalar first) channels can be written.";
  i.parameters.string("file", "", "Output file name inside the run folder (default: <component name>.csv).")
      .optional_value();
  i.parameters.strings("channels", "", "Channels to write, in column order, e.g. [earth.position, earth.distance].");
  i.parameters.strings("columns", "", "Column names replacing the producers' (one per written column, after t_s).")
      .optional_value();
  i.parameters.strings("units", "",
                       "Units of the columns after t_s (one per column, e.g. [1, 1, 1, 1, 1, 1, 1, h]); a column "
                       "whose name ends in _s, _m, ... is renamed to the new unit (period_s -> period_h).")
      .optional_value();
  i.parameters.integer("digits", "12", "Significant digits written.").range(3, 17);
  i.is_output = true;
  return i;
}

CsvWriter::CsvWriter(const Parameters& params, const RunContext& ctx) : Component(params, ctx) {
  channels_ = params.strings("channels");
  if (channels_.empty()) params.fail("channels", "list at least one channel to write");
}

std::vector<Port> CsvWriter::inputs() const {
  std::vector<Port> ports;
  for (const auto& c : channels_) ports.push_back(Port::reads_any(c, "written to the CSV"));
  return ports;
}

std::vector<std::string> CsvWriter::output_files() const {
  return {params_.has("file") ? params_.string("file") : name() + ".csv"};
}

void CsvWriter::connect(Bus& bus) {
  path_ = ctx_.out_dir + "/" + output_files().front();
  digits_ = static_cast<int>(params_.integer("digits"));
  header_ = {"t_s"};
  for (const auto& name : channels_) {
    const BusChannel& ch = bus.channel(name);
    auto columns = [&](std::vector<std::string> fallback) {
      return ch.columns.size() == fallback.size() ? ch.columns : fallback;
    };
    // Cells append the channel's values in SI; write_row converts and formats them.
    auto fmt = [](double v, std::vector<double>& row) { row.push_back(v); };
    // Any channel is accepted by name; what a row can hold is chosen by its declared type.
    if (ch.type.is<double>()) {
      auto in = bus.input<double>(name, this->name());
      for (auto& c : columns({name})) header_.push_back(c);
      cells_.push_back([in, fmt](double t, std::vector<double>& row) { fmt(in.at(t), row); });
    } else if (ch.type.is<Vec3>()) {
      auto in = bus.input<Vec3>(name, this->name());
      for (auto& c : columns({name + "_x", name + "_y", name + "_z"})) header_.push_back(c);
      cells_.push_back([in, fmt](double t, std::vector<double>& row) {
        Vec3 v = in.at(t);
        for (int k = 0; k < 3; ++k) fmt(v[k], row);
      });
    } else if (ch.type.is<Quat>()) {
      auto in = bus.input<Quat>(name, this->name());
      for (auto& c : columns({"q0", "q1", "q2", "q3"})) header_.push_back(c);
      cells_.push_back([in, fmt](double t, std::vector<double>& row) {
        Quat q = in.at(t);
        fmt(q.w(), row);
        fmt(q.x(), row);
        fmt(q.y(), row);
        fmt(q.z(), row);
      });
    } else {
      params_.fail("channels", "channel '" + name + "' holds " + ch.type.name() +
                                   " values, which a CSV row cannot hold; CSV takes Scalar, Vec3 or Quaternion channels");
    }
  }
  if (params_.has("columns")) {
    const auto& names = params_.strings("columns");
    if (names.size() != header_.size() - 1)
      params_.fail("columns", "gives " + std::to_string(names.size()) + " names for " +
                                  std::to_string(header_.size() - 1) + " columns");
    std::copy(names.begin(), names.end(), header_.begin() + 1);
  }
  if (params_.has("units")) {
    const auto& units = params_.strings("units");
    if (units.size() != header_.size() - 1)
      params_.fail("units", "gives " + std::to_string(units.size()) + " units for " + std::to_string(header_.size() - 1) +
                                " columns (" + join(std::vector<std::string>(header_.begin() + 1, header_.end())) + ")");
    for (size_t c = 0; c < units.size(); ++c) {
      Unit u;
      try {
        u = parse_unit(units[c]);
      } catch (const std::invalid_argument& e) {
        params_.fail("units", e.what());
      }
      scale_.push_back(1.0 / u.factor);
      // period_s -> period_h: the suffix after the last '_' names the unit.
      std::string& col = header_[c + 1];
      size_t us = col.rfind('_');
      if (units[c] != "1" && us != std::string::npos) col = col.substr(0, us + 1) + units[c];
    }
  }
}

double CsvWriter::output_bytes_per_sync() const {
  // Up to four columns a channel (a quaternion), each ", -1.234...e+06": digits + 8 characters.
  return 16.0 + double(channels_.size()) * 4.0 * (double(params_.integer("digits")) + 8.0);
}

void CsvWriter::initialize(double t0) {
  out_.open(path_);
  out_.write(join(header_, ",") + "\n");
  write_row(t0);
}

void CsvWriter::advance(double, double t_to) { write_row(t_to); }

void CsvWriter::write_row(double t) {
  values_.clear();
  for (auto& cell : cells_) cell(t, values_);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", t);
  std::string row = buf;
  for (size_t c = 0; c < values_.size(); ++c) {
    std::snprintf(buf, sizeof buf, ",%.*g", digits_, scale_.empty() ? values_[c] : values_[c] * scale_[c]);
    row += buf;
  }
  out_.write(row + "\n");
  ++rows_;
}

void CsvWriter::finalize() {
  out_.commit();
}

std::vector<std::string> CsvWriter::summary() const {
  return {"wrote " + path_ + " (" + std::to_string(rows_) + " rows)"};
}

TIDESURF_REGISTER(CsvWriter)

}  // namespace tidesurf
