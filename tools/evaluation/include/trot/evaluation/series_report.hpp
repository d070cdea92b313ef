#pragma once
// What a person reads of a series: series.md (results, every metric as mean ± sd per team, the
// ball-position histogram, the matches) and the plots ball_position.png (A's frame: A's own goal
// on the left) and goals.png (goals per match).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace trot::evaluation {

std::string seriesMarkdown(const nlohmann::json& series, const std::string& command);
void writeSeriesPlots(const nlohmann::json& series, const std::filesystem::path& dir);

// "1.30 ± 1.16" from a statsJson object; "-" when it has no values.
std::string meanSd(const nlohmann::json& stats, int digits = 2);

}  // namespace trot::evaluation
