// Toy components for graph and runner tests: a source of a Scalar ramp, a relay that doubles
// it, and a sink that records what it read. Registered only in this test program.
#pragma once

#include <memory>
#include <vector>

#include "framework/component.hpp"
#include "framework/registry.hpp"

namespace tidesurf::toy {

// The toy channels: a.x also as a Vec3, so that a scenario can wire two types to one name.
inline constexpr Channel<double> a_x{"a.x", "m", "ramp", {"x_m"}};
inline constexpr Channel<double> b_x{"b.x", "m", "doubled"};
inline constexpr Channel<Vec3> a_x_vector{"a.x", "m", "vector"};

class Source : public Component {
 public:
  using Component::Component;
  static ComponentInfo info() {
    ComponentInfo i;
    i.type = "toy.source";
    i.summary = "t * slope on a.x";
    i.parameters.real("slope", "m/s", "1 m/s", "Ramp slope.").at_least(0);
    i.parameters.real("length", "km", "", "A required length.").optional_value();
    i.parameters.choice("mode", {"ramp", "step"}, "ramp", "Signal shape.");
    i.parameters.integer("random.count", "3", "Nested key.").range(1, 100);
    i.parameters.path("file", "", "An input file.").existing().optional_value();
    i.outputs = {Port::writes(a_x)};
    return i;
  }
  void connect(Bus& bus) override {
    signal_ = std::make_shared<SampledSignal<double>>();
    bus.publish(channel(a_x), name(), signal_);
  }
  void initialize(double t0) override { signal_->append(t0, t0 * params_.real("slope")); }
  void advance(double, double t_to) override { signal_->append(t_to, t_to * params_.real("slope")); }
  std::shared_ptr<SampledSignal<double>> signal_;
};

class Relay : public Component {
 public:
  using Component::Component;
  static ComponentInfo info() {
    ComponentInfo i;
    i.type = "toy.relay";
    i.summary = "b.x = 2 a.x";
    i.inputs = {Port::reads(a_x, "input")};
    i.outputs = {Port::writes(b_x)};
    return i;
  }
  void connect(Bus& bus) override {
    in_ = bus.input(channel(a_x), name());
    signal_ = std::make_shared<SampledSignal<double>>();
    bus.publish(channel(b_x), name(), signal_);
  }
  void initialize(double t0) override { signal_->append(t0, 2 * in_.at(t0)); }
  void advance(double, double t_to) override { signal_->append(t_to, 2 * in_.at(t_to)); }
  Input<double> in_;
  std::shared_ptr<SampledSignal<double>> signal_;
};

class VecSource : public Component {
 public:
  using Component::Component;
  static ComponentInfo info() {
    ComponentInfo i;
    i.type = "toy.vec_source";
    i.summary = "a Vec3 on a.x (for type mismatches)";
    i.outputs = {Port::writes(a_x_vector)};
    return i;
  }
  void connect(Bus&) override {}
};

class Sink : public Component {
 public:
  using Component::Component;
  static ComponentInfo info() {
    ComponentInfo i;
    i.type = "toy.sink";
    i.summary = "records b.x";
    i.inputs = {Port::reads(b_x, "recorded")};
    i.parameters.boolean("read_ahead", "false", "Read one sync interval ahead (to test the bus).");
    i.is_output = true;
    return i;
  }
  void connect(Bus& bus) override { in_ = bus.input(channel(b_x), name()); }
  void initialize(double t0) override { seen.push_back(in_.at(t0)); }
  void advance(double t_from, double t_to) override {
    seen.push_back(in_.at(params_.boolean("read_ahead") ? t_to + (t_to - t_from) : t_to));
  }
  Input<double> in_;
  std::vector<double> seen;
};

}  // namespace tidesurf::toy
