#pragma once
// The cognition module "WhistleDetector": reads AudioData, writes WhistleState.
#include <memory>

#include "trot/audio/whistle_detector.hpp"
#include "trot/framework/config.hpp"
#include "trot/framework/module.hpp"

namespace trot::audio {

// The whistle.* keys (docs/parameters.md#whistle).
void declareAudioConfig(ConfigSchema& schema);
WhistleParams whistleParamsFrom(const Config& config);
std::unique_ptr<Module> makeWhistleDetector(const WhistleParams& params);

}  // namespace trot::audio
