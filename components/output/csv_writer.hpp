// output.csv: chosen channels at every sync time, one row per time, to DIR/<file>.
#pragma once

#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "framework/component.hpp"
#include "framework/output_file.hpp"

namespace tidesurf {

class CsvWriter : public Component {
 public:
  CsvWriter(const Parameters& params, const RunContext& ctx);
  static ComponentInfo info();

  std::vector<Port> inputs() const override;
  void connect(Bus& bus) override;
  void initialize(double t0) override;
  void advance(double t_from, double t_to) override;
  void finalize() override;
  std::vector<std::string> summary() const override;
  double output_bytes_per_sync() const override;
  std::vector<std::string> output_files() const override;

 private:
  void write_row(double t);
  std::string path_;
  std::vector<std::string> channels_;
  std::vector<std::string> header_;
  // One reader per channel, appending its columns (SI) to a row.
  std::vector<std::function<void(double, std::vector<double>&)>> cells_;
  std::vector<double> values_;  ///< the row being written
  std::vector<double> scale_;  ///< per column: SI -> requested unit (empty: SI)
  int digits_ = 12;
  OutputFile out_;
  long rows_ = 0;
};

}  // namespace tidesurf
