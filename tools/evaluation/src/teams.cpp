#include "trot/evaluation/teams.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <stdexcept>

#include "trot/framework/field_model.hpp"

namespace trot::evaluation {
namespace {
namespace fs = std::filesystem;
constexpr std::string_view kRevision = "rev:";

// A revision goes into a shell command line: only the characters git revisions are made of.
bool plainRevision(const std::string& rev) {
  if (rev.empty() || rev.front() == '-') return false;
  for (char c : rev) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '-' || c == '/' || c == '~' || c == '^';
    if (!ok) return false;
  }
  return true;
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string folderName(const std::string& rev) {
  std::string name = "behaviors-";
  for (char c : rev) name += (c == '/' || c == '~' || c == '^') ? '_' : c;
  return name;
}
}  // namespace

Team parseTeam(const std::string& spec) {
  if (spec == "chaser") return {spec, "chaser", ""};
  if (spec == "lua") return {spec, "lua", ""};
  if (spec == "baseline") return {spec, "lua", std::string(kRevision) + baselineRevision()};
  if (spec.starts_with(kRevision)) {
    if (!plainRevision(spec.substr(kRevision.size())))
      throw std::invalid_argument("team '" + spec + "': not a git revision");
    return {spec, "lua", spec};
  }
  std::error_code ec;
  if (!fs::is_directory(spec, ec)) {
    throw std::invalid_argument("team '" + spec +
                                "': not lua, chaser, baseline, rev:REV or a folder of Lua behaviours");
  }
  return {spec, "lua", fs::absolute(spec).lexically_normal().string()};
}

std::string baselineRevision() {
  const std::string path = dataPath("baseline/baseline.yaml");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  const std::string commit = root["commit"] ? root["commit"].as<std::string>() : "";
  if (!plainRevision(commit)) throw std::runtime_error(path + ": no commit of the baseline team");
  return commit;
}

std::string behaviorsFolder(const std::string& behaviors, const fs::path& into) {
  if (!behaviors.starts_with(kRevision)) return behaviors;
  const std::string rev = behaviors.substr(kRevision.size());
  if (!plainRevision(rev)) throw std::runtime_error("'" + behaviors + "': not a git revision");
  const fs::path dir = fs::absolute(into) / folderName(rev);
  fs::remove_all(dir);
  fs::create_directories(dir);
  // git archive gives the tree as the revision has it, whatever the working tree holds.
  const std::string command = "git -C " + quoted(TROT_SOURCE_DIR) + " archive --format=tar " + quoted(rev) +
                              " behaviors/lua | tar -x -C " + quoted(dir.string()) + " --strip-components=2";
  const std::string checked = "set -o pipefail; " + command;
  const std::string shell = "bash -c " + quoted(checked);
  if (std::system(shell.c_str()) != 0 || !fs::exists(dir / "main.lua"))
    throw std::runtime_error("cannot extract behaviors/lua of revision '" + rev + "' from " + TROT_SOURCE_DIR);
  return dir.string();
}

std::vector<std::string> matchArguments(const Team& team, const std::string& colour, const fs::path& into) {
  std::vector<std::string> args{"--" + colour + "-strategy", team.engine};
  if (team.engine == "lua" && !team.behaviors.empty())
    args.insert(args.end(), {"--" + colour + "-behaviors", behaviorsFolder(team.behaviors, into)});
  return args;
}

}  // namespace trot::evaluation
