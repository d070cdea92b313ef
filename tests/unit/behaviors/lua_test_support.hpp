#pragma once
// Writes scripts into a fresh temporary folder and loads them into an engine with the shipped
// core on the require path.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "trot/behaviors/lua_engine.hpp"

namespace trot::behaviors::testing {

inline std::string libDir() { return std::string(TROT_SOURCE_DIR) + "/behaviors/lua"; }

class ScriptDir {
 public:
  ScriptDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("trot_lua_" + std::to_string(::getpid()) + "_" + std::to_string(counter()++));
    std::filesystem::create_directories(path_);
  }
  ~ScriptDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  std::string path() const { return path_.string(); }
  LoadSpec spec(const std::string& entry, const std::string& root) const {
    return LoadSpec{{path(), libDir()}, (path_ / entry).string(), root};
  }

 private:
  static int& counter() {
    static int c = 0;
    return c;
  }
  std::filesystem::path path_;
};

// A world whose clock advances by 40 ms per tick.
struct TickWorld {
  FrameInfo frame;
  WorldInput input;
  TickWorld() { input.frame = &frame; }
  const WorldInput& next() {
    ++frame.cycle;
    frame.time += 40'000'000;
    return input;
  }
};

// One engine loading one script (main.lua) from its own folder.
struct ScriptRun {
  Rng rng{3};
  EngineLimits limits;
  std::unique_ptr<LuaEngine> engine;
  ScriptDir dir;
  TickWorld world;
  Requests requests;
  bool load(const std::string& script, const std::string& root = "b") {
    dir.write("main.lua", script);
    engine = std::make_unique<LuaEngine>(limits, &rng);
    return engine->load(dir.spec("main.lua", root));
  }
  bool tick() { return engine->tick(world.next(), requests); }
};

// A behaviour whose only state runs `body` every tick (the body starts at line 4).
inline std::string each(const std::string& body) {
  return "b = Behavior('b')\nfunction b.init() b.setState('run') end\nfunction b.run()\n" + body + "\nend\n";
}

}  // namespace trot::behaviors::testing
