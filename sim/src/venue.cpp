#include "trot/sim/venue.hpp"

#include <string>
#include <utility>

#include "trot/framework/yaml_reader.hpp"

namespace trot::sim {
namespace {

using Reader = detail::YamlReader<VenueError>;

// Material keys of the `materials` map: the colour classes by their names, the hall and the
// robots' bodies.
struct MaterialKey {
  const char* name;
  std::uint8_t code;
};
constexpr MaterialKey kMaterials[] = {
    {"hall", 0},
    {"white", 1},
    {"green", 2},
    {"dark_blue", 3},
    {"light_blue", 4},
    {"orange", 5},
    {"yellow", 6},
    {"red", 7},
    {"pink", 8},
    {"black", 9},
    {"robot_body", kRobotBodyMaterial},
};

// A list of N numbers in [min, max].
template <std::size_t N>
std::array<double, N> numbers(const Reader& r, const YAML::Node& parent, const std::string& name,
                              const std::string& path, double min, double max) {
  const YAML::Node node = r.child(parent, name, path);
  if (!node.IsSequence() || node.size() != N)
    r.fail(node, path,
           "expected a list of " + std::to_string(N) + " numbers in [" + detail::formatNumber(min) + ", " +
               detail::formatNumber(max) + "]");
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    YAML::Node holder;  // the shared number check reads a map's key; the item keeps its line
    holder["v"] = node[i];
    out[i] = r.number(holder, "v", path + "[" + std::to_string(i) + "]", min, max);
  }
  return out;
}

void readLight(const Reader& r, const YAML::Node& light, Venue& v) {
  r.allowKeys(light, "light", {"level", "colour", "variation", "match_range"});
  if (light["level"].IsDefined()) v.render.lightLevel = r.number(light, "level", "light.level", 0.2, 2.0);
  if (light["colour"].IsDefined()) v.render.lightColour = numbers<3>(r, light, "colour", "light.colour", 0.2, 1.5);
  if (light["variation"].IsDefined())
    v.render.lightingVariation = r.number(light, "variation", "light.variation", 0.0, 0.6);
  if (light["match_range"].IsDefined()) {
    const auto range = numbers<2>(r, light, "match_range", "light.match_range", 0.2, 1.5);
    if (range[0] > range[1]) r.fail(light["match_range"], "light.match_range", "the first factor exceeds the second");
    v.matchLightMin = range[0];
    v.matchLightMax = range[1];
  }
}

void readCamera(const Reader& r, const YAML::Node& camera, Venue& v) {
  r.allowKeys(camera, "camera", {"noise_y", "noise_uv", "blur"});
  if (camera["noise_y"].IsDefined()) v.render.noiseY = r.number(camera, "noise_y", "camera.noise_y", 0.0, 40.0);
  if (camera["noise_uv"].IsDefined()) v.render.noiseUV = r.number(camera, "noise_uv", "camera.noise_uv", 0.0, 40.0);
  if (camera["blur"].IsDefined()) {
    const std::string blur = r.text(camera, "blur", "camera.blur");
    if (blur != "true" && blur != "false") r.fail(camera["blur"], "camera.blur", "expected true or false");
    v.render.blur = blur == "true";
  }
}

void readMaterials(const Reader& r, const YAML::Node& materials, Venue& v) {
  if (!materials.IsMap()) r.fail(materials, "materials", "expected a map");
  for (const auto& item : materials) {
    const std::string key = item.first.as<std::string>();
    const MaterialKey* found = nullptr;
    for (const auto& m : kMaterials)
      if (key == m.name) found = &m;
    if (found == nullptr) {
      std::string list;
      for (const auto& m : kMaterials) list += (list.empty() ? "" : ", ") + std::string(m.name);
      r.fail(item.first, "materials." + key, "unknown material; allowed: " + list);
    }
    const auto rgb = numbers<3>(r, materials, key, "materials." + key, 0.0, 255.0);
    v.render.palette[found->code] = Rgb{rgb[0], rgb[1], rgb[2]};
    if (found->code == kRobotBodyMaterial) v.render.robotBody = kRobotBodyMaterial;
  }
}

Venue readVenue(const YAML::Node& root, const std::string& sourceName) {
  const Reader r(sourceName);
  if (!root.IsMap())
    throw VenueError(sourceName + ":1: a venue file is a map with format, version, name, light, camera, materials");
  r.allowKeys(root, "", {"format", "version", "name", "light", "camera", "materials"});
  if (r.text(root, "format", "format") != "trot-venue") r.fail(root["format"], "format", "must be 'trot-venue'");
  if (r.number(root, "version", "version", 1, 1) != 1.0) r.fail(root["version"], "version", "unsupported");
  Venue v;  // the simulator's own venue, as far as the file does not say otherwise
  v.sourcePath = sourceName;
  v.name = r.text(root, "name", "name");
  if (root["light"].IsDefined()) readLight(r, root["light"], v);
  if (root["camera"].IsDefined()) readCamera(r, root["camera"], v);
  if (root["materials"].IsDefined()) readMaterials(r, root["materials"], v);
  return v;
}

}  // namespace

Venue defaultVenue() {
  Venue v;
  v.name = "default";
  return v;
}

Venue parseVenue(const std::string& yamlText, const std::string& sourceName) {
  try {
    return readVenue(detail::parseYaml<VenueError>(yamlText, sourceName), sourceName);
  } catch (const YAML::Exception& e) {
    // A node of the wrong kind where a scalar must be (a list as a key, say).
    throw VenueError(sourceName + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

Venue loadVenue(const std::string& path) {
  return parseVenue(detail::readTextFile<VenueError>(path, "venue file"), path);
}

}  // namespace trot::sim
