// Typed channels: a descriptor gives the port, the publish and the read their one type, so a
// mismatch between the two ends of a descriptor does not compile; a mismatch made by wiring
// names in a scenario (`ports:`) is refused when the graph is resolved, naming both types.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <type_traits>

#include "framework/scenario.hpp"
#include "tests/unit/framework/toy_components.hpp"  // registered in test_scenario_graph.cpp

using namespace tidesurf;
using ::testing::HasSubstr;

namespace {

// Whether bus.publish(ChannelRef<C>, producer, shared_ptr<S>) is well-formed: the detection
// that stands in for "does not compile" in a test that must itself compile.
template <class C, class S, class = void>
struct CanPublish : std::false_type {};
template <class C, class S>
struct CanPublish<C, S,
                  std::void_t<decltype(std::declval<Bus&>().publish(std::declval<const ChannelRef<C>&>(), std::string(),
                                                                    std::declval<std::shared_ptr<S>>()))>>
    : std::true_type {};

static_assert(CanPublish<double, SampledSignal<double>>::value, "a Scalar signal publishes on a Scalar channel");
static_assert(!CanPublish<Vec3, SampledSignal<double>>::value, "a Scalar signal must not publish on a Vec3 channel");
static_assert(std::is_same_v<decltype(std::declval<const Bus&>().input(std::declval<const ChannelRef<Vec3>&>(), "")),
                             Input<Vec3>>,
              "a read is typed by its descriptor");

constexpr Channel<Vec3> kPosition{"test.position", "m", "a position", {"x_m", "y_m", "z_m"}};

}  // namespace

TEST(TypedChannels, PortsComeFromTheDescriptor) {
  Port out = Port::writes(kPosition);
  EXPECT_EQ(out.channel, "test.position");
  EXPECT_EQ(out.unit, "m");
  EXPECT_EQ(out.description, "a position");
  EXPECT_STREQ(out.type.name(), "Vec3");
  EXPECT_TRUE(out.type.is<Vec3>());
  EXPECT_EQ(out.columns, (std::vector<std::string>{"x_m", "y_m", "z_m"}));
  Port in = Port::reads_optional(kPosition, "for the test");
  EXPECT_EQ(in.description, "for the test");
  EXPECT_TRUE(in.optional);
  EXPECT_TRUE(in.columns.empty());
  EXPECT_EQ(in.type, out.type);
  EXPECT_TRUE(Port::reads_any("x", "any").type.any());
  EXPECT_NE(ValueType::of<double>(), ValueType::of<Vec3>());
}

TEST(TypedChannels, PublishAndReadRoundTrip) {
  Bus bus;
  const Port port = Port::writes(kPosition);
  bus.declare(port.channel, port.type, "producer", port.columns);
  auto signal = std::make_shared<SampledSignal<Vec3>>();
  bus.publish(ChannelRef(kPosition), "producer", signal);
  signal->append(0.0, Vec3(1, 2, 3));
  signal->append(10.0, Vec3(3, 2, 1));
  Input<Vec3> in = bus.input(ChannelRef(kPosition), "reader");
  ASSERT_TRUE(in.linked());
  EXPECT_EQ(in.at(5.0), Vec3(2, 2, 2));
  EXPECT_EQ(bus.channel("test.position").columns, port.columns);
  // A channel named at run time must be read as its declared type.
  try {
    bus.input<double>("test.position", "reader");
    FAIL() << "read as the wrong type";
  } catch (const RunError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'reader' reads 'test.position' as Scalar but 'producer' produces Vec3"));
  }
  // An unbound optional input is not linked.
  EXPECT_FALSE(bus.input(ChannelRef<Vec3>(kPosition, "absent"), "reader").linked());
}

TEST(TypedChannels, WiringTwoTypesFromYamlIsRefused) {
  // The relay reads a.x as Scalar; `ports:` binds it to the Vec3 channel of the vector source.
  const char* text = R"(scenario: {name: wiring}
time: {start: 0 s, stop: 10 s, sync: 2 s}
components:
  vec:
    type: toy.vec_source
    ports: {a.x: v.x}
  relay:
    type: toy.relay
    ports: {a.x: v.x}
  sink:
    type: toy.sink
)";
  LoadOptions opt;
  opt.quiet = true;
  opt.out_dir = testing::TempDir() + "/tidesurf_typed_channels";
  try {
    Scenario::from_text(text, "wiring.yaml", testing::TempDir(), opt);
    FAIL() << "a Scalar input wired to a Vec3 channel was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("wiring.yaml:7:"));
    EXPECT_THAT(e.what(), HasSubstr("'relay' reads 'v.x' as Scalar but 'vec' produces it as Vec3"));
  }
}
