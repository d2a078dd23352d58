#pragma once
// Landmark sets as JSON values, shared by landmark files and the .parleychar header.
#include <nlohmann/json.hpp>
#include <string>

#include "parley/character/Landmarks.h"

namespace parley::character {

// {"landmarks": [...]}; throws parley::Error naming `where`.
LandmarkSet landmarksFromJson(const nlohmann::json& doc, const std::string& where);
nlohmann::json landmarksToJson(const LandmarkSet& set);

}  // namespace parley::character
