// ephemeris.table: Earth's track from a vector table (JPL Horizons export or CSV), Hermite-
// interpolated (component wrapper of VectorTable).
#pragma once

#include <memory>
#include <optional>

#include "components/ephemeris/ephemeris_ports.hpp"
#include "components/ephemeris/vector_table.hpp"
#include "framework/component.hpp"

namespace tidesurf {

class TableEphemeris : public Component {
 public:
  TableEphemeris(const Parameters& params, const RunContext& ctx);
  static ComponentInfo info();
  void connect(Bus& bus) override;
  void initialize(double t0) override;
  std::vector<std::string> summary() const override;

 private:
  StateVector state(double t) const;
  std::optional<VectorTable> table_;
  EarthSignals earth_;
};

}  // namespace tidesurf
