#include <gtest/gtest.h>

#include "daemon/config/config_error.hpp"
#include "daemon/config/yaml_map.hpp"

namespace lrodom::daemon {
namespace {

std::string error_of(auto&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlMap, WritesAbsentDefaultsIntoTheNode) {
  YAML::Node doc = YAML::Load("{a: 2}");
  YamlMap m(doc, "f.yaml", "");
  EXPECT_EQ(m.number("a", 1.0, at_least(0.0)), 2.0);
  EXPECT_EQ(m.number("b", 0.03, at_least(0.0)), 0.03);
  m.finish();
  EXPECT_EQ(doc["b"].Scalar(), "0.03");  // shortest text, not 0.029999999999999999
}

TEST(YamlMap, UnknownKeyNamesItsPath) {
  YAML::Node doc = YAML::Load("{sub: {speed: 1, sped: 2}}");
  YamlMap top(doc, "f.yaml", "");
  YamlMap sub = top.map("sub");
  sub.number("speed", 1.0, at_least(0.0));
  const std::string e = error_of([&] { sub.finish(); });
  EXPECT_EQ(e, "f.yaml: sub.sped: unknown key (allowed here: speed)");
}

TEST(YamlMap, BadValueNamesPathValueAndAllowed) {
  YAML::Node doc = YAML::Load("{rate: 0, on: yes, v: [1, -2]}");
  YamlMap m(doc, "f.yaml", "x");
  EXPECT_EQ(error_of([&] {
              m.number("rate", 1.0, Range{0.0, 10.0, true, false, "Hz"});
            }),
            "f.yaml: x.rate: 0 is not allowed (0 < value <= 10 Hz)");
  EXPECT_EQ(error_of([&] { m.boolean("on", true); }),
            "f.yaml: x.on: yes is not allowed (true or false)");
  EXPECT_EQ(error_of([&] { m.numbers("v", {}, {2}, above(0.0, "m"), "a size"); }),
            "f.yaml: x.v: [1, -2] is not a size (2 numbers, each > 0 m)");
}

TEST(YamlMap, IntegersTakeHexAndWriteHexDefaults) {
  YAML::Node doc = YAML::Load("{id: 0x3A0}");
  YamlMap m(doc, "f.yaml", "");
  EXPECT_EQ(m.integer("id", 0, 0, 0x7FF, true), 0x3A0u);
  EXPECT_EQ(m.integer("other", 0x400, 0, 0x7FF, true), 0x400u);
  EXPECT_EQ(doc["other"].Scalar(), "0x400");
  EXPECT_FALSE(parse_unsigned("12abc"));
  EXPECT_FALSE(parse_number("1.5m"));
}

}  // namespace
}  // namespace lrodom::daemon
