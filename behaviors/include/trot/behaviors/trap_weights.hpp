#pragma once
// The trap learner's weights file: a versioned text file a robot loads at start-up and saves after
// learning, so that it goes on learning across runs and a team can ship a trained trap.
//
//   trot-trap-weights 1          format and version
//   tilings 32                   the tile coding the weights belong to; each must match the learner's
//   dims 2
//   low 0 -200
//   high 2000 200
//   width 20 50
//   memory 5000
//   checksum 9f0c...             FNV-1a 64 of the weights' IEEE-754 bits, in order, 16 hex digits
//   weights
//   0.25                         `memory` lines, one weight each
//
// A file that does not parse, has another version, another tile coding, the wrong number of
// weights, a non-finite weight or a checksum that does not match is refused with a WeightsError
// naming the file, the line and the field; the weights passed in are then left as they were.
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

#include "trot/behaviors/trap_learner.hpp"

namespace trot::learning {

inline constexpr int kTrapWeightsVersion = 1;

class WeightsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The trained trap shipped with the team (data/trap/trained.weights, found as dataPath finds data).
std::string defaultTrapWeightsPath();

std::uint64_t weightsChecksum(std::span<const float> weights);
// Throws WeightsError when the file cannot be written.
void saveTrapWeights(const std::string& path, const TileCoding& coding, std::span<const float> weights);
// out.size() must be coding.memory; throws WeightsError (out unchanged) on a bad file.
void loadTrapWeights(const std::string& path, const TileCoding& coding, std::span<float> out);

}  // namespace trot::learning
