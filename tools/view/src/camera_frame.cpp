#include "trot/view/camera_frame.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "trot/vision/camera_model.hpp"
#include "trot/vision/color_table_file.hpp"
#include "trot/vision/vision_module.hpp"

namespace trot::view {
namespace {
using nlohmann::json;

// Heights (mm) at which a percept known by bearing and distance is drawn.
constexpr float kBeaconMarkHeightMm = 250.0F;
constexpr float kPlayerMarkHeightMm = 100.0F;
constexpr float kBearingOnlyDistanceMm = 2000.0F;

std::uint8_t clampByte(double v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0)); }

void appendU16(std::string& out, std::uint16_t v) {
  out.push_back(static_cast<char>(v & 0xFF));
  out.push_back(static_cast<char>(v >> 8));
}

void appendU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

// The first colour of the cell's mask (the classifier's order of preference is not the view's
// business: one colour per pixel is enough to see what the table says).
std::uint8_t firstClass(vision::ColorMask mask) {
  return mask == 0 ? 0 : static_cast<std::uint8_t>(std::countr_zero(static_cast<unsigned>(mask)) + 1);
}

void addMark(json& marks, const vision::CameraModel& camera, const char* kind, float bearing, float distanceMm,
             float heightMm) {
  const float d = distanceMm > 0.0F ? distanceMm : kBearingOnlyDistanceMm;
  float px = 0.0F;
  float py = 0.0F;
  const Eigen::Vector3f point(d * std::cos(bearing), d * std::sin(bearing), heightMm);
  if (camera.project(point, px, py)) marks.push_back({{"kind", kind}, {"px", px}, {"py", py}});
}

json marksOf(const firmware::RobotSnapshot& s, int width, int height) {
  vision::CameraModel camera;
  camera.setImageSize(width, height);
  if (s.camera.valid) camera.setPose(s.camera);
  json marks = json::array();
  if (s.ballPercept.seen)
    marks.push_back({{"kind", "ball"},
                     {"px", s.ballPercept.centerPx.x},
                     {"py", s.ballPercept.centerPx.y},
                     {"r", s.ballPercept.diameterPx / 2.0F}});
  for (const Landmark& l : s.landmarks.landmarks)
    addMark(marks, camera, l.type == LandmarkType::Beacon ? "beacon" : "goal", l.bearing, l.distanceMm,
            kBeaconMarkHeightMm);
  for (const PlayerPercept& p : s.players.players)
    addMark(marks, camera, p.redTeam ? "red_player" : "blue_player", p.bearing, p.distanceMm, kPlayerMarkHeightMm);
  for (const Vec2& p : s.linePoints.points) {
    float px = 0.0F;
    float py = 0.0F;
    if (camera.project(Eigen::Vector3f(p.x, p.y, 0.0F), px, py))
      marks.push_back({{"kind", "line"}, {"px", px}, {"py", py}});
  }
  return marks;
}

}  // namespace

std::string cameraFrame(const firmware::CameraShot& shot, const vision::ColorTable* table,
                        const firmware::RobotSnapshot& snapshot) {
  const int width = shot.width;
  const int height = shot.height;
  const std::string marks = marksOf(snapshot, width, height).dump();
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::string out;
  out.reserve(4 + marks.size() + 4 + pixels * 5);
  appendU32(out, static_cast<std::uint32_t>(marks.size()));
  out += marks;
  appendU16(out, shot.width);
  appendU16(out, shot.height);
  const bool classify = table != nullptr && !table->empty();
  std::string classes(pixels, '\0');
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::size_t pair = (i & ~std::size_t{1}) * 2;
    const std::uint8_t y = shot.yuyv[i * 2];
    const std::uint8_t u = shot.yuyv[pair + 1];
    const std::uint8_t v = shot.yuyv[pair + 3];
    const double c = y - 16.0;
    const double d = u - 128.0;
    const double e = v - 128.0;
    out.push_back(static_cast<char>(clampByte(1.164 * c + 1.596 * e)));
    out.push_back(static_cast<char>(clampByte(1.164 * c - 0.392 * d - 0.813 * e)));
    out.push_back(static_cast<char>(clampByte(1.164 * c + 2.017 * d)));
    out.push_back(static_cast<char>(0xFF));
    if (classify) classes[i] = static_cast<char>(firstClass(table->lookup(y, u, v)));
  }
  out += classes;
  return out;
}

std::shared_ptr<const vision::ColorTable> robotColorTable(const Config& config, std::string& error) {
  auto table = std::make_shared<vision::ColorTable>();
  try {
    vision::loadColorTable(vision::visionParametersFrom(config).colorTablePath, *table);
  } catch (const std::exception& e) {
    error = e.what();
  }
  return table;
}

}  // namespace trot::view
