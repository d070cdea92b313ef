#include "trot/framework/parameters.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace trot {
namespace {

enum class Gait : std::uint8_t { Trot, Crawl };
std::optional<Gait> parseGait(std::string_view name) {
  if (name == "trot") return Gait::Trot;
  if (name == "crawl") return Gait::Crawl;
  return std::nullopt;
}
using GaitChoice = param::Choice<Gait, parseGait>;

#define TEST_PARAMETERS(P)                                                               \
  P(param::Int, count, "test.count", 200, (10, 5000), "", "how many")                    \
  P(param::Float, speed, "test.speed_mm_per_s", 250.0, (0.0, 500.0), "mm/s", "how fast") \
  P(param::Bool, enabled, "test.enabled", true, (), "", "whether it runs")               \
  P(param::Text, name, "test.name", "main.lua", (), "", "a file | with a bar")           \
  P(GaitChoice, gait, "test.gait", "trot", ("trot", "crawl"), "", "which gait")          \
  P(param::SecondsAsNs, hold, "test.hold_s", 1.5, (0.0, 10.0), "s", "how long")          \
  P(param::MsAsNs, period, "test.period_ms", 40, (5, 1000), "ms", "how often")           \
  P(param::KibAsBytes, heap, "test.heap_kib", 8, (1, 1024), "KiB", "how much")

struct TestParams {
  TROT_PARAMETERS(TestParams, TEST_PARAMETERS)
  int notConfigured = 7;
};

ConfigSchema testSchema() {
  ConfigSchema s;
  param::declare<TestParams>(s);
  return s;
}

TEST(Parameters, TheDeclarationGivesTheMembersTheirDefaults) {
  const TestParams p;
  EXPECT_EQ(p.count, 200);
  EXPECT_EQ(p.speed, 250.0F);
  EXPECT_TRUE(p.enabled);
  EXPECT_EQ(p.name, "main.lua");
  EXPECT_EQ(p.gait, Gait::Trot);
  EXPECT_EQ(p.hold, 1'500'000'000);
  EXPECT_EQ(p.period, 40'000'000);
  EXPECT_EQ(p.heap, 8U * 1024U);
}

TEST(Parameters, TheSchemaHoldsEachDeclaration) {
  const ConfigSchema s = testSchema();
  EXPECT_EQ(s.keys().size(), 8U);
  const ConfigSchema::Key* speed = s.find("test.speed_mm_per_s");
  ASSERT_NE(speed, nullptr);
  EXPECT_EQ(speed->type, ConfigSchema::Type::Double);
  EXPECT_EQ(std::get<double>(speed->defaultValue), 250.0);
  EXPECT_EQ(speed->min, 0.0);
  EXPECT_EQ(speed->max, 500.0);
  EXPECT_EQ(speed->unit, "mm/s");
  EXPECT_EQ(speed->doc, "how fast");
  const ConfigSchema::Key* gait = s.find("test.gait");
  ASSERT_NE(gait, nullptr);
  EXPECT_EQ(gait->type, ConfigSchema::Type::String);
  EXPECT_EQ(gait->choices, (std::vector<std::string>{"trot", "crawl"}));
  EXPECT_EQ(s.find("test.hold_s")->type, ConfigSchema::Type::Double);
  EXPECT_EQ(s.find("test.period_ms")->type, ConfigSchema::Type::Int);
  EXPECT_EQ(s.find("test.enabled")->type, ConfigSchema::Type::Bool);
}

TEST(Parameters, TheSchemaDefaultsLoadAsTheMembersDefaults) {
  const ConfigSchema s = testSchema();
  const auto loaded = param::load<TestParams>(Config(s));
  const TestParams defaults;
  TestParams::forEachParameter([&](const auto& d) { EXPECT_TRUE(loaded.*d.member == defaults.*d.member) << d.key; });
}

TEST(Parameters, ALoadedStructHoldsTheConfiguredValuesConverted) {
  const ConfigSchema s = testSchema();
  Config config(s);
  config.applyYaml(
      "test:\n  count: 12\n  speed_mm_per_s: 100.5\n  enabled: false\n  name: x.lua\n  gait: crawl\n"
      "  hold_s: 0.25\n  period_ms: 5\n  heap_kib: 3\n",
      "robot.yaml");
  TestParams p;
  p.notConfigured = 9;
  param::load(config, p);
  EXPECT_EQ(p.count, 12);
  EXPECT_EQ(p.speed, 100.5F);
  EXPECT_FALSE(p.enabled);
  EXPECT_EQ(p.name, "x.lua");
  EXPECT_EQ(p.gait, Gait::Crawl);
  EXPECT_EQ(p.hold, 250'000'000);
  EXPECT_EQ(p.period, 5'000'000);
  EXPECT_EQ(p.heap, 3072U);
  EXPECT_EQ(p.notConfigured, 9);  // not a parameter: load leaves it
}

TEST(Parameters, AValueOutOfRangeNamesFileLineKeyRangeAndUnit) {
  const ConfigSchema s = testSchema();
  Config config(s);
  std::string error;
  try {
    config.applyYaml("test:\n  name: a\n  period_ms: 2\n", "robot.yaml");
  } catch (const ConfigError& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("robot.yaml:3"), std::string::npos) << error;
  EXPECT_NE(error.find("'test.period_ms'"), std::string::npos) << error;
  EXPECT_NE(error.find("integer in [5, 1000] ms"), std::string::npos) << error;
  EXPECT_THROW(config.applyOverride("test.gait=gallop"), ConfigError);
}

TEST(Parameters, ADefaultOutsideItsRangeOrAChoiceThatDoesNotParseIsRefused) {
  ConfigSchema s;
  EXPECT_THROW(param::declare<param::Int>(s, "a.count", 5, param::range(10, 20), "", "a count"), std::logic_error);
  EXPECT_THROW(param::declare<param::Text>(s, "a.level", "loud", param::range("quiet", "normal"), "", "a level"),
               std::logic_error);
  EXPECT_THROW(param::declare<GaitChoice>(s, "a.gait", "trot", param::range("trot", "gallop"), "", "a gait"),
               std::logic_error);
  EXPECT_TRUE(s.keys().empty());
}

TEST(Parameters, StageBudgetsShareOneKeyPattern) {
  ConfigSchema s;
  param::declareStageBudget(s, "Vision", 8000, "vision");
  const ConfigSchema::Key* key = s.find("stage.Vision.budget_us");
  ASSERT_NE(key, nullptr);
  EXPECT_EQ(key->unit, "us");
  EXPECT_EQ(key->min, 10.0);
  EXPECT_EQ(key->max, 1000000.0);
  Config config(s);
  config.applyOverride("stage.Vision.budget_us=500");
  EXPECT_EQ(param::stageBudget(config, "Vision"), 500'000);
  EXPECT_EQ(param::stageBudget(config, "Undeclared"), 0);
}

TEST(Parameters, TheTableHasASectionPerPrefixAndARowPerKey) {
  ConfigSchema s = testSchema();
  param::declareStageBudget(s, "Vision", 8000, "vision");
  const std::string table = param::parameterTable(s);
  EXPECT_NE(table.find("Sections: [stage](#stage) · [test](#test)"), std::string::npos) << table;
  EXPECT_NE(table.find("\n## stage\n"), std::string::npos);
  EXPECT_NE(table.find("\n## test\n\n| key | type | default | range | unit | meaning |\n"), std::string::npos);
  EXPECT_NE(table.find("| `test.speed_mm_per_s` | number | `250` | [0, 500] | mm/s | how fast |\n"), std::string::npos)
      << table;
  EXPECT_NE(table.find("| `test.gait` | string | `\"trot\"` | one of trot, crawl |  | which gait |\n"),
            std::string::npos);
  EXPECT_NE(table.find("| `test.name` | string | `\"main.lua\"` | any string |  | a file \\| with a bar |\n"),
            std::string::npos);
}

}  // namespace
}  // namespace trot
