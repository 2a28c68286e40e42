#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "framework/runner.hpp"
#include "framework/scenario.hpp"
#include "tests/unit/framework/toy_components.hpp"

using namespace tidesurf;
using ::testing::HasSubstr;

namespace tidesurf::toy {
TIDESURF_REGISTER(Source)
TIDESURF_REGISTER(Relay)
TIDESURF_REGISTER(VecSource)
TIDESURF_REGISTER(Sink)
}  // namespace tidesurf::toy

namespace {

const char* kChain = R"(scenario: {name: chain}
time: {start: 0 s, stop: 10 s, sync: 2 s}
components:
  src:
    type: toy.source
    slope: 3 m/s
  relay:
    type: toy.relay
  sink:
    type: toy.sink
)";

std::unique_ptr<Scenario> load(const std::string& text, LoadOptions opt = {}) {
  opt.quiet = true;
  // One folder per test: ctest runs the tests of this file as parallel processes.
  if (opt.out_dir.empty())
    opt.out_dir = testing::TempDir() + "/tidesurf_graph_" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
  return Scenario::from_text(text, "test.yaml", testing::TempDir(), opt);
}

// The message of the InputError that loading `text` raises.
std::string error_of(const std::string& text, LoadOptions opt = {}) {
  try {
    load(text, opt);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  size_t p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

}  // namespace

TEST(ScenarioGraph, ResolvesProducersBeforeConsumers) {
  auto sc = load(kChain);
  ASSERT_EQ(sc->order.size(), 3u);
  EXPECT_EQ(sc->nodes[sc->order[0]].name, "src");
  EXPECT_EQ(sc->nodes[sc->order[2]].name, "sink");
  EXPECT_THAT(sc->plan(), HasSubstr("reads  a.x : Scalar  <- src"));
}

TEST(ScenarioGraph, RunsEverySyncIntervalAndWritesAManifest) {
  auto sc = load(kChain);
  RunReport r = run_scenario(*sc);
  auto& sink = dynamic_cast<toy::Sink&>(*sc->nodes[2].component);
  ASSERT_EQ(sink.seen.size(), 6u);  // t = 0, 2, ..., 10
  EXPECT_DOUBLE_EQ(sink.seen.back(), 2 * 3.0 * 10.0);
  std::ifstream f(sc->context.out_dir + "/manifest.json");
  std::string text((std::istreambuf_iterator<char>(f)), {});
  EXPECT_THAT(text, HasSubstr("\"status\": \"ok\""));
  EXPECT_THAT(text, HasSubstr("\"slope\": \"3 m/s\""));
  EXPECT_THAT(text, HasSubstr("\"scenario_text\""));
}

TEST(ScenarioGraph, BuildsOnlyWhatTheRequestedOutputsNeed) {
  std::string text = std::string(kChain) + "  unused:\n    type: toy.source\n    ports: {a.x: c.x}\noutputs: [sink]\n";
  auto sc = load(text);
  EXPECT_EQ(sc->order.size(), 3u);
  EXPECT_THAT(sc->plan(), HasSubstr("not built"));
  EXPECT_THAT(sc->plan(), HasSubstr("unused (toy.source)"));
}

TEST(ScenarioGraph, ReadingAheadIsAnErrorNotAStaleValue) {
  auto sc = load(replace(kChain, "type: toy.sink", "type: toy.sink\n    read_ahead: true"));
  try {
    run_scenario(*sc);
    FAIL();
  } catch (const RunError& e) {
    EXPECT_THAT(e.what(), HasSubstr("channel 'b.x' read by 'sink' at t = 4 s, outside what 'relay' has produced ([0, 2] s)"));
  }
}

TEST(ScenarioGraph, UnknownTypeSuggestsTheClosest) {
  EXPECT_THAT(error_of(replace(kChain, "toy.relay", "toy.rely")),
              HasSubstr("test.yaml:8:11: key 'components.relay.type': unknown component type 'toy.rely'; did you mean 'toy.relay'?"));
}

TEST(ScenarioGraph, UnknownKeySuggestsTheClosest) {
  EXPECT_THAT(error_of(replace(kChain, "slope: 3 m/s", "slop: 3 m/s")),
              HasSubstr("test.yaml:6:5: key 'components.src.slop': unknown key 'slop'; did you mean 'slope'?"));
  EXPECT_THAT(error_of(replace(kChain, "slope: 3 m/s", "random: {cuont: 2}")),
              HasSubstr("key 'components.src.random.cuont': unknown key 'cuont'; did you mean 'count'?"));
}

TEST(ScenarioGraph, ValuesNeedUnitsOfTheRightDimension) {
  EXPECT_THAT(error_of(replace(kChain, "slope: 3 m/s", "slope: 3")),
              HasSubstr("key 'components.src.slope': '3' has no unit; slope is a length/time, e.g. '3 m/s'"));
  EXPECT_THAT(error_of(replace(kChain, "slope: 3 m/s", "slope: 3 kg")),
              HasSubstr("'3 kg' is a mass but slope needs a length/time (e.g. in m/s)"));
  EXPECT_THAT(error_of(replace(kChain, "slope: 3 m/s", "slope: 3 deg")),
              HasSubstr("'3 deg' is an angle but slope needs a length/time (e.g. in m/s)"));
  EXPECT_THAT(error_of(replace(kChain, "slope: 3 m/s", "slope: -3 m/s")),
              HasSubstr("value '-3 m/s' is out of range; valid: [0, inf) m/s"));
  EXPECT_THAT(error_of(replace(kChain, "slope: 3 m/s", "mode: stp")),
              HasSubstr("'stp' is not valid; did you mean 'step'? valid: ramp, step"));
  EXPECT_THAT(error_of(replace(kChain, "start: 0 s", "start: 0 m")), HasSubstr("key 'time.start'"));
}

TEST(ScenarioGraph, MissingFileNamesThePlace) {
  EXPECT_THAT(error_of(replace(kChain, "slope: 3 m/s", "file: no/such/shape.obj")),
              HasSubstr("test.yaml:6:5: key 'components.src.file': file not found: "));
}

TEST(ScenarioGraph, CyclesAreReported) {
  // relay2 reads b.x (the relay's output) and feeds a.x back: src must then go.
  std::string text = R"(time: {start: 0 s, stop: 1 s, sync: 1 s}
components:
  relay:
    type: toy.relay
  back:
    type: toy.relay
    ports: {a.x: b.x, b.x: a.x}
  sink:
    type: toy.sink
)";
  EXPECT_THAT(error_of(text), HasSubstr("the components form a cycle: "));
  EXPECT_THAT(error_of(text), HasSubstr("relay -> back -> relay"));
}

TEST(ScenarioGraph, TwoProducersOfOneChannel) {
  std::string text = std::string(kChain) + "  src2:\n    type: toy.source\n";
  EXPECT_THAT(error_of(text), HasSubstr("test.yaml:11:3: key 'components.src2': channel 'a.x' is produced by both 'src' (line 4) and 'src2'"));
}

TEST(ScenarioGraph, MissingProducerAndTypeMismatch) {
  std::string none = R"(components:
  sink:
    type: toy.sink
)";
  EXPECT_THAT(error_of(none), HasSubstr("'sink' (toy.sink) needs channel 'b.x' (Scalar), which no component produces; add one of: toy.relay"));
  EXPECT_THAT(error_of(replace(replace(kChain, "type: toy.source", "type: toy.vec_source"), "slope: 3 m/s", "")),
              HasSubstr("'relay' reads 'a.x' as Scalar but 'src' produces it as Vec3"));
}

TEST(ScenarioGraph, MalformedYamlGivesTheLine) {
  EXPECT_THAT(error_of("components:\n  a: [1, 2\n"), HasSubstr("test.yaml:3:1: malformed YAML"));
}

TEST(ScenarioGraph, CommandLineOverrides) {
  LoadOptions opt;
  opt.overrides = {"components.src.slope=5 m/s", "time.stop=4 s"};
  auto sc = load(kChain, opt);
  EXPECT_DOUBLE_EQ(sc->nodes[0].component->params().real("slope"), 5.0);
  EXPECT_DOUBLE_EQ(sc->context.t_stop, 4.0);
  opt.overrides = {"components.src.slope=5"};
  EXPECT_THAT(error_of(kChain, opt), HasSubstr("--set: key 'components.src.slope': '5' has no unit"));
  opt.overrides = {"components.src.slope"};
  EXPECT_THAT(error_of(kChain, opt), HasSubstr("is not key.path=value"));
}

TEST(ScenarioGraph, NothingRequested) {
  EXPECT_THAT(error_of("components:\n  src:\n    type: toy.source\n"), HasSubstr("nothing to compute"));
  EXPECT_THAT(error_of(std::string(kChain) + "outputs: [snk]\n"), HasSubstr("no component named 'snk'; did you mean 'sink'?"));
}
