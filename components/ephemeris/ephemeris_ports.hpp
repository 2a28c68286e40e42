// The ports every ephemeris component writes, so that swapping `type:` changes nothing else.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "components/channels/shared_channels.hpp"
#include "components/ephemeris/hyperbola_orbit.hpp"
#include "framework/component.hpp"
#include "framework/math.hpp"
#include "framework/parameters.hpp"
#include "framework/units.hpp"

namespace tidesurf {

/// The `gm` parameter of every ephemeris, its default Earth's GM of framework/math.hpp (the one
/// definition; 15 digits print it exactly as 398600.435436 km^3/s^2).
inline void declare_earth_gm(ParameterSet& p) {
  p.real("gm", "km^3/s^2", format_quantity(constants::GM_earth, "km^3/s^2", 15),
         "Earth's GM (DE430), published on earth.gm for the tide and the torque.")
      .above(0);
}

inline std::vector<Port> ephemeris_outputs() {
  return {Port::writes(channels::earth_position), Port::writes(channels::earth_velocity),
          Port::writes(channels::earth_distance), Port::writes(channels::earth_gm)};
}

/// The signals behind those ports, all from one state function: what every ephemeris publishes.
struct EarthSignals {
  std::shared_ptr<FunctionSignal<Vec3>> position, velocity;
  std::shared_ptr<FunctionSignal<double>> distance;

  /// Publish earth.position, .velocity, .distance (from `state`) and earth.gm as `owner`'s (on
  /// the channels its ports are bound to).
  void publish(Bus& bus, const Component& owner, const std::function<StateVector(double)>& state, double gm) {
    position = std::make_shared<FunctionSignal<Vec3>>([state](double t) { return state(t).r; });
    velocity = std::make_shared<FunctionSignal<Vec3>>([state](double t) { return state(t).v; });
    distance = std::make_shared<FunctionSignal<double>>([state](double t) { return state(t).r.norm(); });
    bus.publish(owner.channel(channels::earth_position), owner.name(), position);
    bus.publish(owner.channel(channels::earth_velocity), owner.name(), velocity);
    bus.publish(owner.channel(channels::earth_distance), owner.name(), distance);
    bus.publish(owner.channel(channels::earth_gm), owner.name(), std::make_shared<ConstantSignal<double>>(gm));
  }
  /// The span of times the source can answer (reads outside it fail).
  void produced(double t_begin, double t_end) {
    position->produced(t_begin, t_end);
    velocity->produced(t_begin, t_end);
    distance->produced(t_begin, t_end);
  }
};

}  // namespace tidesurf
