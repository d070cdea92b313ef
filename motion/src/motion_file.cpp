#include "trot/motion/motion_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "trot/util/read_file.hpp"

namespace trot::motion {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// Smoothstep's peak slope is 1.5 times its mean: a smooth key is checked with that factor.
constexpr double kSmoothPeak = 1.5;

class LineParser {
 public:
  LineParser(const std::string& source, int line, std::string_view text) : source_(source), line_(line) {
    std::size_t i = 0;
    while (i < text.size()) {
      while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r')) ++i;
      if (i >= text.size()) break;
      const std::size_t start = i;
      while (i < text.size() && text[i] != ' ' && text[i] != '\t' && text[i] != '\r') ++i;
      tokens_.push_back(text.substr(start, i - start));
    }
  }
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw MotionFileError(source_ + ":" + std::to_string(line_) + ": " + field + ": " + what);
  }
  std::size_t size() const { return tokens_.size(); }
  std::string_view token(std::size_t i) const { return tokens_[i]; }
  void expectCount(std::size_t count, const std::string& field, const std::string& usage) const {
    if (tokens_.size() != count) fail(field, "expected '" + usage + "'");
  }
  double number(std::size_t i, const std::string& field, double min, double max) const {
    if (i >= tokens_.size()) fail(field, "missing value");
    const std::string_view t = tokens_[i];
    double value = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(value))
      fail(field, "'" + std::string(t) + "' is not a number");
    if (value < min || value > max) {
      std::ostringstream out;
      out << "value " << t << " out of range [" << min << ", " << max << "]";
      fail(field, out.str());
    }
    return value;
  }
  int integer(std::size_t i, const std::string& field, int min, int max) const {
    const double value = number(i, field, min, max);
    if (value != std::floor(value)) fail(field, "'" + std::string(tokens_[i]) + "' is not a whole number");
    return static_cast<int>(value);
  }
  bool yesNo(std::size_t i, const std::string& field) const {
    if (tokens_[i] == "yes") return true;
    if (tokens_[i] == "no") return false;
    fail(field, "'" + std::string(tokens_[i]) + "' must be yes or no");
  }

 private:
  const std::string& source_;
  int line_;
  std::vector<std::string_view> tokens_;
};

template <typename Enum, std::size_t N>
bool lookup(std::string_view text, const std::array<std::string_view, N>& names, Enum& out) {
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i] == text) {
      out = static_cast<Enum>(i);
      return true;
    }
  }
  return false;
}

constexpr std::array<std::string_view, 6> kCategoryNames = {"shot", "trap", "judge", "save", "getup", "other"};
constexpr std::array<std::string_view, 6> kAreaNames = {"NL", "NC", "NR", "FL", "FC", "FR"};
constexpr std::array<std::string_view, 5> kDirectionNames = {"left", "left_oblique", "forward", "right_oblique",
                                                             "right"};
constexpr std::array<std::string_view, 3> kInterpolationNames = {"linear", "smooth", "step"};

template <std::size_t N>
std::string choices(const std::array<std::string_view, N>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

void checkKeySpeeds(const KeyframeMotion& motion, const RobotModel& model) {
  for (std::size_t k = 1; k < motion.keys.size(); ++k) {
    const Keyframe& key = motion.keys[k];
    if (key.interpolation == Interpolation::Step) continue;  // a step key holds, then jumps: checked below
    const double factor = key.interpolation == Interpolation::Smooth ? kSmoothPeak : 1.0;
    for (std::size_t j = 0; j < hal::kJointCount; ++j) {
      const double delta = std::abs(key.angles[j] - motion.keys[k - 1].angles[j]);
      const double speed = factor * delta / (key.duration * kMotionStepMs * 1e-3);
      const JointSpec& spec = model.joint(static_cast<hal::Joint>(j));
      if (speed > spec.speed + 1e-6) {
        std::ostringstream out;
        out << motion.source << ":" << key.line << ": key." << hal::jointName(static_cast<hal::Joint>(j))
            << ": moves at " << speed << " rad/s, the joint allows [0, " << spec.speed
            << "]; lengthen the key or shrink the change";
        throw MotionFileError(out.str());
      }
    }
  }
}

}  // namespace

std::string_view categoryName(MotionCategory category) { return kCategoryNames[static_cast<std::size_t>(category)]; }
std::string_view areaName(ShotArea area) { return kAreaNames[static_cast<std::size_t>(area)]; }
std::string_view directionName(ShotDirection d) { return kDirectionNames[static_cast<std::size_t>(d)]; }
float nominalDirectionRad(ShotDirection d) {
  constexpr std::array<float, 5> kDegrees = {90.0F, 45.0F, 0.0F, -45.0F, -90.0F};
  return kDegrees[static_cast<std::size_t>(d)] * std::numbers::pi_v<float> / 180.0F;
}

JointArray KeyframeMotion::poseAt(int step, const JointArray& start) const {
  step = std::clamp(step, 0, std::max(0, totalSteps - 1));
  const JointArray* from = &start;
  int begin = 0;
  for (const Keyframe& key : keys) {
    if (step < begin + key.duration) {
      // Step s of a key of d steps lands at (s + 1) / d: the last step of a key is its pose.
      const double t = static_cast<double>(step - begin + 1) / key.duration;
      double w = t;
      if (key.interpolation == Interpolation::Smooth) w = t * t * (3.0 - 2.0 * t);
      if (key.interpolation == Interpolation::Step) w = t >= 1.0 ? 1.0 : 0.0;
      JointArray out;
      for (std::size_t j = 0; j < hal::kJointCount; ++j)
        out[j] = static_cast<float>((*from)[j] + w * (key.angles[j] - (*from)[j]));
      return out;
    }
    begin += key.duration;
    from = &key.angles;
  }
  return keys.empty() ? start : keys.back().angles;
}

KeyframeMotion parseMotion(std::string_view text, const std::string& source, const RobotModel& model) {
  KeyframeMotion motion;
  motion.source = source;
  bool header = false;
  bool haveName = false;
  bool haveKind = false;
  bool haveInterruptible = false;
  bool haveEffect = false;
  int contactLine = 0;
  int lineNumber = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++lineNumber;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const LineParser p(source, lineNumber, line);
    if (p.size() == 0) {
      if (end >= text.size()) break;
      continue;
    }
    const std::string_view keyword = p.token(0);
    if (!header) {
      if (keyword != "trot-motion") p.fail("header", "the first line must be 'trot-motion 1'");
      p.expectCount(2, "header", "trot-motion 1");
      p.integer(1, "header.version", 1, 1);
      header = true;
    } else if (keyword == "name") {
      p.expectCount(2, "name", "name NAME");
      const std::string_view name = p.token(1);
      if (name.size() > kMaxMotionNameLength)
        p.fail("name", "longer than " + std::to_string(kMaxMotionNameLength) + " characters");
      for (const char c : name)
        if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_'))
          p.fail("name", "'" + std::string(name) + "' may use only a-z, 0-9 and _");
      motion.name = name;
      haveName = true;
    } else if (keyword == "kind") {
      p.expectCount(2, "kind", "kind " + choices(kCategoryNames));
      if (!lookup(p.token(1), kCategoryNames, motion.category))
        p.fail("kind", "'" + std::string(p.token(1)) + "' is not one of " + choices(kCategoryNames));
      haveKind = true;
    } else if (keyword == "interruptible") {
      p.expectCount(2, "interruptible", "interruptible yes|no");
      motion.interruptible = p.yesNo(1, "interruptible");
      haveInterruptible = true;
    } else if (keyword == "shot") {
      p.expectCount(3, "shot", "shot AREA DIRECTION");
      if (!lookup(p.token(1), kAreaNames, motion.area))
        p.fail("shot.area", "'" + std::string(p.token(1)) + "' is not one of " + choices(kAreaNames));
      if (!lookup(p.token(2), kDirectionNames, motion.direction))
        p.fail("shot.direction", "'" + std::string(p.token(2)) + "' is not one of " + choices(kDirectionNames));
      motion.isAreaShot = true;
    } else if (keyword == "contact") {
      p.expectCount(3, "contact", "contact FIRST_STEP LAST_STEP");
      motion.contactFirst = p.integer(1, "contact.first", 0, 100000);
      motion.contactLast = p.integer(2, "contact.last", motion.contactFirst, 100000);
      motion.hasContact = true;
      contactLine = lineNumber;
    } else if (keyword == "effect") {
      p.expectCount(10, "effect", "effect direction DEG speed MM_PER_S reach MM point X Y");
      if (p.token(1) != "direction" || p.token(3) != "speed" || p.token(5) != "reach" || p.token(7) != "point")
        p.fail("effect", "expected 'effect direction DEG speed MM_PER_S reach MM point X Y'");
      motion.effect.directionRad = static_cast<float>(p.number(2, "effect.direction", -180, 180) * kDeg);
      motion.effect.speedMmPerS = static_cast<float>(p.number(4, "effect.speed", 0, 6000));
      motion.effect.reachMm = static_cast<float>(p.number(6, "effect.reach", 1, 300));
      motion.effect.pointX = static_cast<float>(p.number(8, "effect.point.x", -400, 400));
      motion.effect.pointY = static_cast<float>(p.number(9, "effect.point.y", -400, 400));
      haveEffect = true;
    } else if (keyword == "key") {
      p.expectCount(3 + hal::kJointCount, "key",
                    "key STEPS linear|smooth|step and 15 angles in degrees (head tilt pan nod, LF, RF, LH, RH)");
      Keyframe key;
      key.line = lineNumber;
      key.duration = p.integer(1, "key.steps", 1, 2000);
      if (!lookup(p.token(2), kInterpolationNames, key.interpolation))
        p.fail("key.interpolation", "'" + std::string(p.token(2)) + "' is not one of " + choices(kInterpolationNames));
      for (std::size_t j = 0; j < hal::kJointCount; ++j) {
        const JointSpec& spec = model.joint(static_cast<hal::Joint>(j));
        const std::string field = "key." + std::string(hal::jointName(static_cast<hal::Joint>(j)));
        key.angles[j] = static_cast<float>(p.number(3 + j, field, spec.min / kDeg, spec.max / kDeg) * kDeg);
      }
      motion.keys.push_back(key);
      motion.totalSteps += key.duration;
    } else {
      p.fail("line", "unknown keyword '" + std::string(keyword) +
                         "'; expected name, kind, interruptible, shot, contact, effect or key");
    }
    if (end >= text.size()) break;
  }
  const std::string at = source + ":" + std::to_string(lineNumber) + ": ";
  if (!header) throw MotionFileError(source + ":1: header: the first line must be 'trot-motion 1'");
  if (!haveName) throw MotionFileError(at + "name: missing");
  if (!haveKind) throw MotionFileError(at + "kind: missing (" + choices(kCategoryNames) + ")");
  if (!haveInterruptible) throw MotionFileError(at + "interruptible: missing (yes or no)");
  if (motion.keys.empty()) throw MotionFileError(at + "key: a motion needs at least one key");
  if (motion.hasContact && motion.contactLast >= motion.totalSteps)
    throw MotionFileError(source + ":" + std::to_string(contactLine) +
                          ": contact.last: " + std::to_string(motion.contactLast) + " out of range [0, " +
                          std::to_string(motion.totalSteps - 1) + "] (the motion's steps)");
  if (motion.hasContact != haveEffect) throw MotionFileError(at + "effect: 'contact' and 'effect' go together");
  if (motion.category == MotionCategory::Shot && !motion.hasContact)
    throw MotionFileError(at + "contact: a shot needs a contact phase and an effect");
  if (motion.isAreaShot && motion.category != MotionCategory::Shot)
    throw MotionFileError(at + "shot: only a motion of kind shot can serve an area");
  checkKeySpeeds(motion, model);
  return motion;
}

KeyframeMotion loadMotion(const std::string& path, const RobotModel& model) {
  std::string text;
  std::string error;
  if (!readFileCapped(path, kMaxMotionFileBytes, text, error)) throw MotionFileError(error + " (motion file)");
  return parseMotion(text, path, model);
}

MotionLibrary::MotionLibrary(std::vector<KeyframeMotion> motions) : motions_(std::move(motions)) {
  std::sort(motions_.begin(), motions_.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  for (std::size_t i = 1; i < motions_.size(); ++i)
    if (motions_[i].name == motions_[i - 1].name)
      throw MotionFileError(motions_[i].source + ":1: name: '" + motions_[i].name + "' is also defined in " +
                            motions_[i - 1].source);
  shots_.fill(-1);
  for (std::size_t i = 0; i < motions_.size(); ++i) {
    const KeyframeMotion& m = motions_[i];
    if (!m.isAreaShot) continue;
    int& slot = shots_[static_cast<std::size_t>(m.area) * kShotDirectionCount + static_cast<std::size_t>(m.direction)];
    if (slot >= 0)
      throw MotionFileError(m.source + ":1: shot: area " + std::string(areaName(m.area)) + " direction " +
                            std::string(directionName(m.direction)) + " is also served by " +
                            motions_[static_cast<std::size_t>(slot)].source);
    slot = static_cast<int>(i);
  }
}

int MotionLibrary::indexOf(std::string_view name) const {
  const auto it = std::lower_bound(motions_.begin(), motions_.end(), name,
                                   [](const KeyframeMotion& m, std::string_view n) { return m.name < n; });
  if (it == motions_.end() || it->name != name) return -1;
  return static_cast<int>(it - motions_.begin());
}

const KeyframeMotion* MotionLibrary::find(std::string_view name) const {
  const int i = indexOf(name);
  return i < 0 ? nullptr : &motions_[static_cast<std::size_t>(i)];
}

BallEffectQuery MotionLibrary::ballEffect(std::string_view name, int step) const {
  BallEffectQuery q;
  const KeyframeMotion* m = find(name);
  if (m == nullptr) return q;
  q.known = true;
  q.inContact = m->inContact(step);
  q.effect = m->effect;
  return q;
}

const KeyframeMotion* MotionLibrary::shot(ShotArea area, ShotDirection direction) const {
  const int i = shots_[static_cast<std::size_t>(area) * kShotDirectionCount + static_cast<std::size_t>(direction)];
  return i < 0 ? nullptr : &motions_[static_cast<std::size_t>(i)];
}

std::string defaultMotionDir() { return defaultDataDir() + "/motions"; }

MotionLibrary loadMotionLibrary(const std::string& dir, const RobotModel& model) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw MotionFileError(dir + ":0: not a folder of motion files");
  std::vector<std::string> paths;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".motion") paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  std::vector<KeyframeMotion> motions;
  motions.reserve(paths.size());
  for (const auto& path : paths) motions.push_back(loadMotion(path, model));
  return MotionLibrary(std::move(motions));
}

}  // namespace trot::motion
