#pragma once
// Sound: the microphones' blocks that arrived since the last cognition cycle, and what the
// whistle detector made of them.
#include <array>
#include <cstdint>

#include "trot/framework/fields.hpp"
#include "trot/framework/fixed_vector.hpp"
#include "trot/framework/representation.hpp"
#include "trot/hal/types.hpp"

namespace trot {

struct AudioSamples {
  std::array<std::int16_t, hal::kAudioBlockSamples> samples{};  // interleaved left, right
  hal::TimeNs timestamp = 0;
  std::uint64_t sequence = 0;
  TROT_FIELDS(samples, timestamp, sequence)
};

// Written by the loop before the modules run (a cognition input, logged for replay).
struct AudioData {
  TROT_REPRESENTATION(AudioData);
  // A 40 ms cycle brings two 20 ms blocks; a late cycle up to the backend's queue.
  FixedVector<AudioSamples, 8> blocks;
  std::uint64_t lostBlocks = 0;  // gaps in the blocks' sequence since start-up
  TROT_FIELDS(blocks, lostBlocks)
};

struct WhistleState {
  TROT_REPRESENTATION(WhistleState);
  bool heard = false;            // a whistle was recognised in this cycle's sound
  hal::TimeNs lastOnset = -1;    // when the last recognised whistle began (robot time), -1: never
  float lastPitchHz = 0.0F;      // its strongest frequency
  float tonality = 0.0F;         // this cycle's best window: the band's peak over the noise floor
  float level = 0.0F;            // that window's peak amplitude, share of full scale
  std::uint32_t whistles = 0;    // recognised since start-up
  TROT_FIELDS(heard, lastOnset, lastPitchHz, tonality, level, whistles)
};

}  // namespace trot
