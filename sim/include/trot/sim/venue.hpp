#pragma once
// A venue: what the simulator's camera sees besides the field's geometry, read from a venue file
// (data/venues/*.yaml): the materials' colours (carpet, lines, hall, ball, uniforms, robot
// bodies, goal and beacon colours), the hall's light (colour, level, how it varies over the
// field and how far it changes during a match) and the camera's noise and blur. A venue that
// nobody tuned the vision on tests how well a colour table learnt on its own images holds.
//
//   const trot::sim::Venue venue = trot::sim::loadVenue("data/venues/hall_b.yaml");
//   trot::sim::Renderer renderer(field, venue.render, seed);
#include <stdexcept>
#include <string>

#include "trot/sim/renderer.hpp"

namespace trot::sim {

struct VenueError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Venue {
  std::string name;
  std::string sourcePath;
  RenderOptions render;
  // The light factor over a match (a cloud, a stand light switched on): frames of the venue are
  // rendered at factors in [matchLightMin, matchLightMax], scaling luma and chroma alike.
  double matchLightMin = 1.0;
  double matchLightMax = 1.0;
};

// The simulator's own venue: the default renderer options, constant light.
Venue defaultVenue();
// Parses venue YAML; errors name `sourceName`:line, the key and what is allowed (VenueError).
Venue parseVenue(const std::string& yamlText, const std::string& sourceName);
Venue loadVenue(const std::string& path);

}  // namespace trot::sim
