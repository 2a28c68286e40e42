// ephemeris.hyperbola: Earth on a two-body hyperbola about the asteroid (component wrapper of
// HyperbolaOrbit).
#pragma once

#include <limits>
#include <memory>

#include "components/ephemeris/ephemeris_ports.hpp"
#include "components/ephemeris/hyperbola_orbit.hpp"
#include "framework/component.hpp"

namespace tidesurf {

class HyperbolaEphemeris : public Component {
 public:
  HyperbolaEphemeris(const Parameters& params, const RunContext& ctx);
  static ComponentInfo info();
  void connect(Bus& bus) override;
  void initialize(double t0) override;

 private:
  HyperbolaOrbit orbit_;
  double offset_ = 0.0;  ///< orbit time = bus time + offset (scenario epoch vs perigee epoch)
  EarthSignals earth_;
};

}  // namespace tidesurf
