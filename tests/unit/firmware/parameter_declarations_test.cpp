// Every module's parameter struct against the firmware's schema: the struct's defaults are the
// schema's, and each key reaches its own member and no other.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "../../../firmware/src/health/health_monitor.hpp"
#include "../../../worldmodel/src/module_parameters.hpp"
#include "trot/behaviors/lua_behavior.hpp"
#include "trot/firmware/config_schema.hpp"
#include "trot/framework/field_model.hpp"
#include "trot/motion/motion_control.hpp"
#include "trot/vision/vision_module.hpp"
#include "trot/worldmodel/self_localisation.hpp"

namespace trot {
namespace {

const ConfigSchema& schema() {
  static const ConfigSchema s = firmware::makeConfigSchema();
  return s;
}

// A value of the key's type, in its range, other than its default.
std::string otherValue(const ConfigSchema::Key& key) {
  std::ostringstream out;
  out.precision(17);
  switch (key.type) {
    case ConfigSchema::Type::Int: {
      const auto max = static_cast<long long>(key.max);
      out << (std::get<long long>(key.defaultValue) != max ? max : static_cast<long long>(key.min));
      break;
    }
    case ConfigSchema::Type::Double:
      out << (std::get<double>(key.defaultValue) != key.max ? key.max : key.min);
      break;
    case ConfigSchema::Type::Bool:
      out << (std::get<bool>(key.defaultValue) ? "false" : "true");
      break;
    case ConfigSchema::Type::String: {
      const std::string& current = std::get<std::string>(key.defaultValue);
      std::string other = current + "x";
      for (const std::string& choice : key.choices)
        if (choice != current) other = choice;
      out << other;
      break;
    }
  }
  return out.str();
}

template <class S>
void expectDefaultsAreTheSchemas() {
  const S declared{};
  const auto loaded = param::load<S>(Config(schema()));
  S::forEachParameter([&](const auto& d) {
    ASSERT_NE(schema().find(d.key), nullptr) << d.key;
    EXPECT_TRUE(schema().find(d.key)->defaultValue == Config::Value(d.defaultValue)) << d.key;
    EXPECT_TRUE(declared.*d.member == loaded.*d.member) << d.key;
  });
}

template <class S>
void expectEachKeyMovesOnlyItsMember() {
  const auto defaults = param::load<S>(Config(schema()));
  S::forEachParameter([&](const auto& set) {
    Config config(schema());
    config.applyOverride(std::string(set.key) + "=" + otherValue(*schema().find(set.key)));
    const auto loaded = param::load<S>(config);
    S::forEachParameter([&](const auto& seen) {
      const bool moved = !(loaded.*seen.member == defaults.*seen.member);
      EXPECT_EQ(moved, std::string(seen.key) == set.key) << set.key << " set, " << seen.key << " seen";
    });
  });
}

template <class S>
void expectDeclaredOnce() {
  expectDefaultsAreTheSchemas<S>();
  expectEachKeyMovesOnlyItsMember<S>();
}

TEST(ParameterDeclarations, EachStructsDefaultsAreTheSchemasAndEachKeyReachesItsMember) {
  expectDeclaredOnce<worldmodel::LocalisationParams>();
  expectDeclaredOnce<worldmodel::SelfLocatorParams>();
  expectDeclaredOnce<worldmodel::BallLocatorParams>();
  expectDeclaredOnce<worldmodel::TeamCommParams>();
  expectDeclaredOnce<motion::MotionControlParameters>();
  expectDeclaredOnce<motion::WalkParameters>();
  expectDeclaredOnce<motion::HeadParameters>();
  expectDeclaredOnce<vision::VisionParameters>();
  expectDeclaredOnce<vision::RecognitionParameters>();
  expectDeclaredOnce<behaviors::LuaBehaviorSettings>();
  expectDeclaredOnce<behaviors::EngineLimits>();
  expectDeclaredOnce<firmware::HealthParameters>();
}

TEST(ParameterDeclarations, ConvertedKeysArriveInTheMembersUnits) {
  Config config(schema());
  for (const char* o :
       {"worldmodel.contact_hold_s=2.5", "worldmodel.team_send_period_ms=100", "worldmodel.ball_method=kalman",
        "behavior.lua.memory_kib=512", "motion.walk.max_turn=2", "vision.color_table=my.ctab"})
    config.applyOverride(o);
  EXPECT_EQ(param::load<worldmodel::SelfLocatorParams>(config).contactHold, 2'500'000'000);
  EXPECT_EQ(param::load<worldmodel::TeamCommParams>(config).sendPeriod, 100'000'000);
  EXPECT_EQ(param::load<worldmodel::BallLocatorParams>(config).method, worldmodel::BallMethod::Kalman);
  EXPECT_EQ(behaviors::luaBehaviorSettings(config, "", 1).limits.memoryBytes, 512U * 1024U);
  EXPECT_EQ(motion::motionParametersFromConfig(config).walk.maxTurnRadPerS, 2.0F);
  EXPECT_EQ(vision::visionParametersFrom(config).colorTablePath, "my.ctab");
  EXPECT_EQ(vision::visionParametersFrom(Config(schema())).colorTablePath, dataPath("colortables/default.ctab"));
}

TEST(ParameterDeclarations, EveryKeySaysWhatItMeans) {
  for (const auto& [name, key] : schema().keys()) EXPECT_FALSE(key.doc.empty()) << name;
}

}  // namespace
}  // namespace trot
