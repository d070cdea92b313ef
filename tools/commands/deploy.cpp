// trot deploy ROBOT: puts a built firmware package (or only its Lua behaviours or config) on a
// robot over ssh and rsync, records the deployed commit there, and can roll back.
//
// Robot-side layout, under --root (/ on a robot; a temporary folder for a stand-in robot):
//   var/lib/trot/version            commit, package version, mode and time of the last deploy
//   var/lib/trot/version.previous   the same for the one before
//   var/lib/trot/packages/current.deb, previous.deb   the installed package and the one before
//   usr/share/trot/behaviors/       the Lua behaviours (--lua-only syncs this folder)
//   etc/trot/robot.yaml             the robot's config layer (--config-only syncs it)
// The test record a build must carry: test-results next to the package, i.e. in the build folder
// (written by toolchain/cross-test.sh after ctest): `result=passed` and the package's commit.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "trot/build/version.hpp"

namespace {
namespace fs = std::filesystem;

struct DeployOptions {
  std::string robot;
  int port = 22;
  std::string identity;
  std::vector<std::string> sshOptions;
  std::string root = "/";
  std::string buildDir = "build/robot-aarch64";
  std::string package;
  std::string luaDir = "behaviors/lua";
  std::string configFile = "toolchain/packaging/robot.yaml";
  std::string restart = "systemctl restart trot.service";
  std::string install;  // dpkg | extract; default: dpkg when root is /, extract otherwise
  bool luaOnly = false;
  bool configOnly = false;
  bool rollback = false;
  bool dryRun = false;
  bool force = false;
};

struct DeployError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

std::string joinQuoted(const std::vector<std::string>& argv) {
  std::string line;
  for (const auto& a : argv) line += (line.empty() ? "" : " ") + quote(a);
  return line;
}

// Runs argv (no local shell); returns the exit status, and stdout in *output if asked.
int run(const std::vector<std::string>& argv, std::string* output = nullptr) {
  int pipeFds[2] = {-1, -1};
  if (output != nullptr && ::pipe(pipeFds) != 0) throw DeployError("pipe failed");
  const pid_t pid = ::fork();
  if (pid < 0) throw DeployError("fork failed");
  if (pid == 0) {
    if (output != nullptr) {
      ::dup2(pipeFds[1], STDOUT_FILENO);
      ::close(pipeFds[0]);
      ::close(pipeFds[1]);
    }
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    std::fprintf(stderr, "trot deploy: cannot run %s\n", args[0]);
    ::_exit(127);
  }
  if (output != nullptr) {
    ::close(pipeFds[1]);
    std::array<char, 4096> buffer{};
    ssize_t n = 0;
    while ((n = ::read(pipeFds[0], buffer.data(), buffer.size())) > 0) output->append(buffer.data(), static_cast<std::size_t>(n));
    ::close(pipeFds[0]);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

class Robot {
 public:
  explicit Robot(const DeployOptions& o) : o_(o) {
    ssh_ = {"ssh", "-p", std::to_string(o.port), "-o", "BatchMode=yes"};
    if (!o.identity.empty()) ssh_.insert(ssh_.end(), {"-i", o.identity});
    for (const auto& opt : o.sshOptions) ssh_.insert(ssh_.end(), {"-o", opt});
    root_ = o.root;
    while (root_.size() > 1 && root_.back() == '/') root_.pop_back();
    if (root_ == "/") root_.clear();
  }
  // A path on the robot, under its root.
  std::string path(const std::string& p) const { return root_ + p; }
  std::string state() const { return path("/var/lib/trot"); }

  // Runs a POSIX shell script on the robot; throws on failure unless allowed.
  int shell(const std::string& script, std::string* output = nullptr, bool allowFailure = false) const {
    std::vector<std::string> argv = ssh_;
    argv.push_back(o_.robot);
    argv.push_back("sh -c " + quote(script));
    const int rc = run(argv, output);
    if (rc != 0 && !allowFailure)
      throw DeployError("on " + o_.robot + ": command failed (exit " + std::to_string(rc) + "): " + script);
    return rc;
  }

  // rsync from a local path to a robot path; itemized changes go to *changes.
  void rsync(const std::vector<std::string>& flags, const std::string& from, const std::string& to,
             bool dryRun, std::string* changes) const {
    std::vector<std::string> argv{"rsync", "-e", joinQuoted(ssh_), "--itemize-changes"};
    if (dryRun) argv.push_back("--dry-run");
    argv.insert(argv.end(), flags.begin(), flags.end());
    argv.push_back(from);
    argv.push_back(o_.robot + ":" + to);
    const int rc = run(argv, changes);
    if (rc != 0) throw DeployError("rsync to " + o_.robot + ":" + to + " failed (exit " + std::to_string(rc) + ")");
  }

 private:
  const DeployOptions& o_;
  std::vector<std::string> ssh_;
  std::string root_;
};

std::map<std::string, std::string> parseKeyValues(const std::string& text) {
  std::map<std::string, std::string> kv;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) kv[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return kv;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string utcNow() {
  const auto t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::array<char, 32> buf{};
  std::strftime(buf.data(), buf.size(), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf.data();
}

std::string localCommit() {
  std::string out;
  if (run({"git", "rev-parse", "--short=12", "HEAD"}, &out) != 0) return "unknown";
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::string findPackage(const DeployOptions& o) {
  if (!o.package.empty()) {
    if (!fs::is_regular_file(o.package)) throw DeployError("package " + o.package + " does not exist");
    return o.package;
  }
  fs::path newest;
  auto newestTime = fs::file_time_type::min();
  if (fs::is_directory(o.buildDir)) {
    for (const auto& e : fs::directory_iterator(o.buildDir)) {
      const auto name = e.path().filename().string();
      if (name.rfind("trot_", 0) == 0 && e.path().extension() == ".deb" && e.last_write_time() > newestTime) {
        newest = e.path();
        newestTime = e.last_write_time();
      }
    }
  }
  if (newest.empty())
    throw DeployError("no trot_*.deb in " + o.buildDir + " (cmake --build " + o.buildDir + " --target package)");
  return newest.string();
}

std::string debField(const std::string& package, const std::string& field) {
  std::string out;
  if (run({"dpkg-deb", "-f", package, field}, &out) != 0) throw DeployError("dpkg-deb cannot read " + package);
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

// The commit in a package version 0.1.0+<count>.g<commit>[.dirty]
std::string commitOfVersion(const std::string& version) {
  const auto g = version.rfind(".g");
  if (g == std::string::npos) return "unknown";
  std::string c = version.substr(g + 2);
  const auto dirty = c.find(".dirty");
  if (dirty != std::string::npos) c = c.substr(0, dirty) + "-dirty";
  return c;
}

// Refuses a build whose recorded tests failed, are missing, or belong to another commit.
// The record sits next to the package: <build-dir>/test-results.
void checkTests(const DeployOptions& o, const std::string& package, const std::string& commit) {
  const fs::path record = fs::path(package).parent_path() / "test-results";
  std::string problem;
  if (!fs::exists(record)) {
    problem = "no test record " + record.string() + " (run toolchain/cross-test.sh)";
  } else {
    auto kv = parseKeyValues(readFile(record));
    if (kv["result"] != "passed")
      problem = "the tests of this build failed (" + record.string() + ": result=" + kv["result"] + ", failed=" + kv["failed"] + ")";
    else if (kv["commit"] != commit)
      problem = "the test record is for commit " + kv["commit"] + ", the package is " + commit;
  }
  if (problem.empty()) return;
  if (!o.force) throw DeployError("refusing to deploy: " + problem + "; --force deploys anyway");
  std::cerr << "trot deploy: --force: " << problem << "\n";
}

std::string versionText(const std::string& commit, const std::string& version, const std::string& mode) {
  return "commit=" + commit + "\npackage=" + version + "\nmode=" + mode + "\ndeployed=" + utcNow() + "\n";
}

std::string installScript(const DeployOptions& o, const Robot& r, const std::string& deb) {
  const bool dpkg = o.install.empty() ? r.path("/").size() == 1 : o.install == "dpkg";
  if (dpkg) return "dpkg -i " + quote(deb);
  // A robot whose root is a folder (a stand-in): unpack the package into it.
  return "dpkg-deb -x " + quote(deb) + " " + quote(r.path("/"));
}

std::string restartScript(const DeployOptions& o) { return o.restart.empty() ? "true" : o.restart; }

int deployFull(const DeployOptions& o, const Robot& r) {
  const std::string package = findPackage(o);
  const std::string version = debField(package, "Version");
  const std::string arch = debField(package, "Architecture");
  const std::string commit = commitOfVersion(version);
  checkTests(o, package, commit);
  std::string current;
  r.shell("cat " + quote(r.state() + "/version") + " 2>/dev/null || true", &current);
  const auto was = parseKeyValues(current);
  std::cout << "trot deploy: " << o.robot << ": " << (was.count("package") ? was.at("package") : std::string("nothing"))
            << " -> trot " << version << " (" << arch << ", commit " << commit << ")\n";
  if (o.dryRun) {
    std::cout << "dry run: would copy " << package << ", install it (" << installScript(o, r, "current.deb")
              << "), restart (" << restartScript(o) << "), keep the current package for --rollback\n";
    return 0;
  }
  const std::string packages = r.state() + "/packages";
  r.shell("mkdir -p " + quote(packages));
  std::string changes;
  r.rsync({"--checksum"}, package, packages + "/incoming.deb", false, &changes);
  const std::string s = quote(r.state());
  const std::string script =
      "set -e; cd " + s + "; " +
      "if [ -f packages/current.deb ]; then mv -f packages/current.deb packages/previous.deb; " +
      "[ -f version ] && mv -f version version.previous; fi; " + "mv -f packages/incoming.deb packages/current.deb; " +
      installScript(o, r, r.state() + "/packages/current.deb") + "; " + "printf '%s' " +
      quote(versionText(commit, version, "full")) + " > version; " + restartScript(o);
  r.shell(script);
  std::cout << "trot deploy: installed trot " << version << " on " << o.robot << " and restarted\n";
  return 0;
}

int deployRollback(const DeployOptions& o, const Robot& r) {
  std::string previous;
  r.shell("cat " + quote(r.state() + "/version.previous") + " 2>/dev/null || true", &previous);
  const auto kv = parseKeyValues(previous);
  if (!kv.count("package")) throw DeployError("nothing to roll back to on " + o.robot + " (no previous deploy recorded)");
  std::cout << "trot deploy: " << o.robot << ": rolling back to trot " << kv.at("package") << "\n";
  if (o.dryRun) return 0;
  const std::string script =
      "set -e; cd " + quote(r.state()) + "; test -f packages/previous.deb; " +
      "mv -f packages/previous.deb packages/swap.deb; mv -f packages/current.deb packages/previous.deb; "
      "mv -f packages/swap.deb packages/current.deb; mv -f version.previous version.swap; mv -f version version.previous; " +
      "mv -f version.swap version; " + installScript(o, r, r.state() + "/packages/current.deb") + "; " +
      restartScript(o);
  r.shell(script);
  std::cout << "trot deploy: " << o.robot << " runs trot " << kv.at("package") << " again\n";
  return 0;
}

int deployLua(const DeployOptions& o, const Robot& r) {
  if (!fs::is_directory(o.luaDir)) throw DeployError("no behaviour folder " + o.luaDir);
  const std::string target = r.path("/usr/share/trot/behaviors/");
  std::string changes;
  r.rsync({"-rlc", "--delete"}, (fs::path(o.luaDir) / "").string(), target, o.dryRun, &changes);
  std::cout << (o.dryRun ? "dry run: would change:\n" : "changed:\n") << (changes.empty() ? "(nothing)\n" : changes);
  if (!o.dryRun)
    r.shell("mkdir -p " + quote(r.state()) + " && printf '%s\\n' " + quote("lua_commit=" + localCommit() + " " + utcNow()) +
            " >> " + quote(r.state() + "/version"));
  // No restart: the running firmware watches the folder and hot-reloads it between ticks.
  return 0;
}

int deployConfig(const DeployOptions& o, const Robot& r) {
  if (!fs::is_regular_file(o.configFile)) throw DeployError("no config file " + o.configFile);
  r.shell("mkdir -p " + quote(r.path("/etc/trot")));
  std::string changes;
  r.rsync({"-c"}, o.configFile, r.path("/etc/trot/robot.yaml"), o.dryRun, &changes);
  std::cout << (o.dryRun ? "dry run: would change:\n" : "changed:\n") << (changes.empty() ? "(nothing)\n" : changes);
  if (!o.dryRun && !changes.empty()) r.shell(restartScript(o));
  return 0;
}

void setup(CLI::App& root) {
  auto* cmd = root.add_subcommand("deploy", "deploy the firmware package, Lua behaviours or config to a robot (ssh + rsync)");
  auto o = std::make_shared<DeployOptions>();
  cmd->add_option("ROBOT", o->robot, "[user@]host of the robot")->required();
  cmd->add_option("--port", o->port, "ssh port")->check(CLI::Range(1, 65535));
  cmd->add_option("--identity,-i", o->identity, "ssh private key");
  cmd->add_option("--ssh-option,-o", o->sshOptions, "extra ssh -o option (repeatable)");
  cmd->add_option("--root", o->root, "the robot's root folder (a stand-in robot: a folder)");
  cmd->add_option("--build-dir", o->buildDir, "cross build folder with the package and test record");
  cmd->add_option("--package", o->package, "package to deploy (default: newest trot_*.deb in --build-dir)");
  cmd->add_option("--lua-dir", o->luaDir, "behaviour folder for --lua-only");
  cmd->add_option("--config", o->configFile, "robot config layer for --config-only");
  cmd->add_option("--restart", o->restart, "command on the robot that restarts the firmware");
  cmd->add_option("--install", o->install, "how the robot installs the package")->check(CLI::IsMember({"dpkg", "extract"}));
  auto* lua = cmd->add_flag("--lua-only", o->luaOnly, "sync the behaviour folder only (the firmware hot-reloads it)");
  auto* cfg = cmd->add_flag("--config-only", o->configOnly, "sync the robot's config only, then restart");
  auto* back = cmd->add_flag("--rollback", o->rollback, "reinstall the previous package");
  lua->excludes(cfg)->excludes(back);
  cfg->excludes(back);
  cmd->add_flag("--dry-run,-n", o->dryRun, "show what would change, change nothing");
  cmd->add_flag("--force", o->force, "deploy even if the build's tests failed or were not recorded");
  cmd->callback([o] {
    try {
      const Robot robot(*o);
      const auto start = std::chrono::steady_clock::now();
      int rc = 0;
      if (o->luaOnly)
        rc = deployLua(*o, robot);
      else if (o->configOnly)
        rc = deployConfig(*o, robot);
      else if (o->rollback)
        rc = deployRollback(*o, robot);
      else
        rc = deployFull(*o, robot);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      std::cout << "trot deploy: done in " << static_cast<long>(ms) << " ms\n";
      trot::tools::exitCode() = rc;
    } catch (const std::exception& e) {
      std::cerr << "trot deploy: " << e.what() << "\n";
      trot::tools::exitCode() = 1;
    }
  });
}
}  // namespace

TROT_COMMAND("deploy", setup);
