// Fuzzes the venue-file parser with arbitrary YAML: it may refuse (VenueError), never crash or
// accept a value out of range.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "trot/sim/venue.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const trot::sim::Venue v =
        trot::sim::parseVenue(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
    const auto& r = v.render;
    if (r.lightLevel < 0.2 || r.lightLevel > 2.0 || v.matchLightMin > v.matchLightMax || r.noiseY < 0.0 ||
        r.noiseY > 40.0 || r.noiseUV < 0.0 || r.noiseUV > 40.0)
      std::abort();
    for (const auto& m : r.palette)
      if (m.r < 0.0 || m.r > 255.0 || m.g < 0.0 || m.g > 255.0 || m.b < 0.0 || m.b > 255.0) std::abort();
  } catch (const trot::sim::VenueError&) {
  }
  return 0;
}
