#pragma once
// The view's JSON: what the page draws of a robot's snapshot, of the simulator's truth and of the
// field. Built by the server's threads, never by the loops.
#include <nlohmann/json.hpp>
#include <string_view>

#include "trot/firmware/view_probe.hpp"
#include "trot/framework/field_model.hpp"
#include "trot/view/truth.hpp"

namespace trot::view {

std::string_view roleName(PlayerRole role);
// "red3", "blue1".
std::string robotName(bool red, int player);

// The robot's beliefs, behaviour, messages and percepts.
nlohmann::json robotJson(const firmware::RobotSnapshot& s);
// The score, clock and state; the robots' true poses and penalties under "robots".
nlohmann::json truthJson(const FieldTruth& truth);
// The lines, goals and beacons, for drawing.
nlohmann::json fieldJson(const FieldModel& field);

}  // namespace trot::view
