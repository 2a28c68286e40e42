// spin.cvode and spin.rk4 as framework components, in a graph with a toy body (inertia only)
// and a toy ephemeris (the test-local hyperbola): the published channels are the propagator's
// dense output, reads outside the produced span fail, the named orientation is met at perigee,
// tumbling starts from the SAM state, and bad parameters are input errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "components/body/body_channels.hpp"
#include "components/spin/attitude.hpp"
#include "components/spin/cvode_propagator.hpp"
#include "components/spin/initial_spin.hpp"
#include "components/spin/spin_component_base.hpp"
#include "flyby_fixture.hpp"
#include "framework/registry.hpp"
#include "framework/runner.hpp"
#include "framework/scenario.hpp"

using namespace tidesurf;
using ::testing::HasSubstr;

namespace tidesurf::spin_test {

// body.model with only the inertia set (all the spin components read).
class ToyBody : public Component {
 public:
  using Component::Component;
  static ComponentInfo info() {
    ComponentInfo i;
    i.type = "test.body";
    i.summary = "inertia only";
    i.parameters.reals("moments", "1", "[0.61, 0.965, 1.0]", "A, B, C (kg m^2)").size(3);
    i.outputs = {Port::writes(channels::body_model)};
    return i;
  }
  void connect(Bus& bus) override {
    auto b = std::make_shared<BodyModel>();
    const auto& m = params_.reals("moments");
    b->inertia = Vec3(m[0], m[1], m[2]).asDiagonal();
    bus.publish(channel(channels::body_model), name(), std::make_shared<ConstantSignal<BodyModelPtr>>(b));
  }
};

// Earth on the test hyperbola (Apophis 2029 numbers), defined at every time.
class ToyEarth : public Component {
 public:
  using Component::Component;
  static ComponentInfo info() {
    ComponentInfo i;
    i.type = "test.earth";
    i.summary = "test hyperbola";
    i.outputs = {Port::writes(channels::earth_position), Port::writes(channels::earth_velocity),
                 Port::writes(channels::earth_gm)};
    return i;
  }
  void connect(Bus& bus) override {
    const double inf = std::numeric_limits<double>::infinity();
    auto p = std::make_shared<FunctionSignal<Vec3>>([](double t) { return test::Hyperbola{}.earth(t); });
    auto v = std::make_shared<FunctionSignal<Vec3>>([](double t) { return test::Hyperbola{}.earth_velocity(t); });
    p->produced(-inf, inf);
    v->produced(-inf, inf);
    bus.publish(channel(channels::earth_position), name(), p);
    bus.publish(channel(channels::earth_velocity), name(), v);
    bus.publish(channel(channels::earth_gm), name(), std::make_shared<ConstantSignal<double>>(test::Hyperbola{}.gm));
  }
};

// A sink so that the spin component is needed by the graph.
class ToySink : public Component {
 public:
  using Component::Component;
  static ComponentInfo info() {
    ComponentInfo i;
    i.type = "test.sink";
    i.summary = "reads the spin channels";
    i.inputs = {Port::reads(channels::body_attitude), Port::reads(channels::body_omega),
                Port::reads(channels::body_omega_dot), Port::reads(channels::body_spin_period)};
    i.is_output = true;
    return i;
  }
  void connect(Bus&) override {}
};

TIDESURF_REGISTER(ToyBody)
TIDESURF_REGISTER(ToyEarth)
TIDESURF_REGISTER(ToySink)

}  // namespace tidesurf::spin_test

namespace {

/// The running test's own output folder: ctest runs the tests of this file as parallel
/// processes, and a shared folder let two of them write the same manifest at once.
std::string out_dir_of_this_test(const std::string& stem) {
  return testing::TempDir() + "/" + stem + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

std::unique_ptr<Scenario> load(const std::string& spin_block, const std::string& window = "start: -3 h, stop: 3 h, sync: 600 s") {
  LoadOptions opt;
  opt.quiet = true;
  opt.out_dir = out_dir_of_this_test("tidesurf_spin_components");
  const std::string text = "scenario: {name: spin_test}\n"
                           "time: {" + window + "}\n"
                           "components:\n"
                           "  body: {type: test.body}\n"
                           "  earth: {type: test.earth}\n"
                           "  spin:\n" + spin_block +
                           "  sink: {type: test.sink}\n";
  return Scenario::from_text(text, "spin_test.yaml", testing::TempDir(), opt);
}

template <class T>
const Signal<T>& signal_of(const Scenario& sc, const std::string& name) {
  return dynamic_cast<const Signal<T>&>(*sc.bus.channel(name).signal);
}

std::string input_error(const std::string& spin_block) {
  try {
    load(spin_block);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(SpinComponents, ChannelsAreThePropagatorsDenseOutputBetweenSyncTimes) {
  // Tumbling start: omega varies non-linearly, so a resampled (interpolated) signal would
  // differ from the integrator's own interpolant between sync times.
  auto sc = load("    type: spin.cvode\n    rtol: 1e-10\n    spin: {mode: tumbling}\n"
                 "    orientation: {quaternion: [1, 0, 0, 0]}\n");
  run_scenario(*sc);
  const Vec3 moments(0.61, 0.965, 1.0);
  const TumblingSpin sam = short_axis_mode_spin(moments, 27.38 * 3600, 263 * 3600);
  test::Hyperbola h;
  RigidBodyModel model(Mat3(moments.asDiagonal()), [h](double t) { return h.earth(t); }, h.gm);
  CvodeOptions o;
  o.rtol = 1e-10;
  CvodePropagator direct(model, o);
  direct.initialize(-10800.0, Quat::Identity(), sam.w0);
  for (int k = 1; k <= 36; ++k) direct.advance_to(-10800.0 + 600.0 * k);
  const auto& w = signal_of<Vec3>(*sc, "body.omega");
  const auto& q = signal_of<Quat>(*sc, "body.attitude");
  const auto& wd = signal_of<Vec3>(*sc, "body.omega_dot");
  const auto& p = signal_of<double>(*sc, "body.spin_period");
  EXPECT_LT((w.at(-10800.0) - sam.w0).norm(), 1e-9 * sam.w0.norm());  // the SAM start state
  for (double t : {-10800.0, -10500.3, -77.7, 0.0, 1234.5, 10800.0}) {
    const SpinState s = direct.at(t);
    // Same propagator, same steps: identical to the last bit.
    EXPECT_EQ(w.at(t), s.w) << t;
    EXPECT_EQ(wd.at(t), s.w_dot) << t;
    EXPECT_EQ(q.at(t).coeffs(), s.q.coeffs()) << t;
    EXPECT_DOUBLE_EQ(p.at(t), 2 * constants::pi / s.w.norm());
  }
}

TEST(SpinComponents, ReadingBeyondTheProducedSpanIsARunError) {
  auto sc = load("    type: spin.cvode\n    orientation: {quaternion: [1, 0, 0, 0]}\n");
  run_scenario(*sc);
  auto in = sc->bus.input(ChannelRef(channels::body_attitude), "reader");
  EXPECT_NO_THROW(in.at(10800.0));
  try {
    in.at(10900.0);
    FAIL() << "read ahead allowed";
  } catch (const RunError& e) {
    EXPECT_THAT(e.what(), HasSubstr("channel 'body.attitude' read by 'reader' at t = 10900 s, outside what 'spin'"));
  }
}

TEST(SpinComponents, NamedOrientationIsMetAtPerigeeInTheRun) {
  for (const char* type : {"spin.cvode", "spin.rk4"}) {
    for (const char* axis : {"x", "y", "z", "-y"}) {
      auto sc = load(std::string("    type: ") + type + "\n    orientation: {earth_axis: " + axis + "}\n");
      RunReport rep = run_scenario(*sc);
      test::Hyperbola h;
      const Quat target = encounter_target_attitude(parse_encounter_axis(axis), h.earth(0.0), h.earth_velocity(0.0));
      // The run steps exactly as the shooting did, so it meets the target to the shooting
      // tolerance (1e-10 rad), not merely to the integrator's.
      EXPECT_LT(attitude_angle(signal_of<Quat>(*sc, "body.attitude").at(0.0), target), 1e-10) << type << " " << axis;
      bool reported = false;
      for (auto& line : rep.summary) reported |= line.find("met by shooting in") != std::string::npos;
      EXPECT_TRUE(reported) << type << " " << axis;
    }
  }
}

TEST(SpinComponents, TorqueFreePrincipalSpinIsTheClosedForm) {
  // Torque off, spin about the largest moment: q(t) = exp(-W t z_hat) (x) q0 (docs/spin.md).
  auto sc = load("    type: spin.rk4\n    step: 10 s\n    torque: false\n    spin: {period: 30.6 h}\n"
                 "    orientation: {quaternion: [0.5, 0.5, 0.5, 0.5]}\n");
  run_scenario(*sc);
  const double W = 2 * constants::pi / (30.6 * 3600);
  const Quat q0(0.5, 0.5, 0.5, 0.5);
  const auto& q = signal_of<Quat>(*sc, "body.attitude");
  for (double t : {-10800.0, -3333.3, 0.0, 4321.0, 10800.0}) {
    const Quat exact = quat_exp(Vec3(0, 0, -W * (t + 10800.0))) * q0;
    // RK4 on a constant rotation: exact but for rounding over 2160 steps (~1e-13).
    EXPECT_LT(attitude_angle(q.at(t), exact), 1e-11) << t;
  }
}

TEST(SpinComponents, BadParametersAreInputErrorsAtTheirKey) {
  EXPECT_THAT(input_error("    type: spin.cvode\n    orientation: {earth_axis: x, quaternion: [1, 0, 0, 0]}\n"),
              HasSubstr("give one of orientation.earth_axis, orientation.quaternion, orientation.random_index"));
  EXPECT_THAT(input_error("    type: spin.cvode\n    orientation: {quaternion: [0.5, 0, 0, 0]}\n"),
              HasSubstr("spin_test.yaml:"));
  EXPECT_THAT(input_error("    type: spin.cvode\n    orientation: {earth_axis: w}\n"), HasSubstr("earth_axis"));
  EXPECT_THAT(input_error("    type: spin.cvode\n    rtol: 2\n"), HasSubstr("rtol"));
  EXPECT_THAT(input_error("    type: spin.rk4\n    step: 0 s\n"), HasSubstr("step"));
}

TEST(SpinComponents, TumblingWithPeriodsNoShapeCanHaveIsAnInputError) {
  // A near-sphere (moments within 1e-3) cannot have P_psi/P_phi = 9.6 in the short-axis mode.
  auto sc = Scenario::from_text(
      "scenario: {name: t}\ntime: {start: 0 s, stop: 600 s, sync: 600 s}\ncomponents:\n"
      "  body: {type: test.body, moments: [0.999, 0.9995, 1.0]}\n  earth: {type: test.earth}\n"
      "  spin: {type: spin.cvode, spin: {mode: tumbling}}\n  sink: {type: test.sink}\n",
      "t.yaml", testing::TempDir(), LoadOptions{{}, out_dir_of_this_test("tidesurf_spin_t"), true});
  try {
    run_scenario(*sc);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("tumbling"));
    EXPECT_THAT(e.what(), HasSubstr("moments of this shape"));
  }
}
