#include "parley/character/Landmarks.h"

#include "LandmarksJson.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "parley/base/AtomicFile.h"
#include "parley/base/Error.h"

namespace parley::character {

const Landmark* LandmarkSet::find(const std::string& name) const {
    for (const auto& l : landmarks)
        if (l.name == name) return &l;
    return nullptr;
}

void LandmarkSet::set(const Landmark& landmark) {
    for (auto& l : landmarks)
        if (l.name == landmark.name) {
            l = landmark;
            return;
        }
    landmarks.push_back(landmark);
}

bool LandmarkSet::remove(const std::string& name) {
    const auto it =
        std::remove_if(landmarks.begin(), landmarks.end(), [&](const Landmark& l) { return l.name == name; });
    const bool found = it != landmarks.end();
    landmarks.erase(it, landmarks.end());
    return found;
}

const std::vector<LandmarkDefinition>& landmarkCatalogue() {
    // Eye centres are seeds (easy to click on any face) but only align: a character's eyeball
    // may sit deeper or shallower than the template's. Corners and lips carry the shape.
    static const std::vector<LandmarkDefinition> catalogue{
        {"eye_left", "centre of the character's left eye opening", true, true},
        {"eye_right", "centre of the character's right eye opening", true, true},
        {"nose_tip", "the most forward point of the nose", true, false},
        {"mouth_corner_left", "left corner of the mouth, where the lips meet", true, false},
        {"mouth_corner_right", "right corner of the mouth, where the lips meet", true, false},
        {"eye_outer_left", "outer corner of the left eye", false, false},
        {"eye_inner_left", "inner corner of the left eye", false, false},
        {"eye_inner_right", "inner corner of the right eye", false, false},
        {"eye_outer_right", "outer corner of the right eye", false, false},
        {"brow_left", "middle of the left eyebrow", false, false},
        {"brow_right", "middle of the right eyebrow", false, false},
        {"nose_bridge", "the bridge of the nose between the eyes", false, false},
        {"upper_lip_mid", "middle of the upper lip's edge", false, false},
        {"lower_lip_mid", "middle of the lower lip's edge", false, false},
        {"chin", "the front of the chin", false, false},
        {"jaw_left", "the left angle of the jaw, below the ear", false, false},
        {"jaw_right", "the right angle of the jaw, below the ear", false, false},
        {"forehead", "middle of the forehead, above the brows", false, false},
    };
    return catalogue;
}

const LandmarkDefinition* findLandmarkDefinition(const std::string& name) {
    for (const auto& d : landmarkCatalogue())
        if (name == d.name) return &d;
    return nullptr;
}

std::vector<std::string> guessSeedNames() {
    std::vector<std::string> names;
    for (const auto& d : landmarkCatalogue())
        if (d.guessSeed) names.emplace_back(d.name);
    return names;
}

void validateLandmarks(const LandmarkSet& set, const std::string& where) {
    std::set<std::string> seen;
    for (const auto& l : set.landmarks) {
        if (l.name.empty()) throw Error(where, "a landmark has no name");
        if (!findLandmarkDefinition(l.name))
            throw Error(where,
                        "unknown landmark '" + l.name + "' (see parley-cli character landmarks --help for the names)");
        if (!seen.insert(l.name).second) throw Error(where, "landmark '" + l.name + "' appears twice");
        for (double c : l.position)
            if (!std::isfinite(c)) throw Error(where, "landmark '" + l.name + "' has a non-finite coordinate");
    }
}

LandmarkSet landmarksFromJson(const nlohmann::json& doc, const std::string& where) {
    if (!doc.is_object() || !doc.contains("landmarks") || !doc["landmarks"].is_array())
        throw Error(where, "expected an object with a \"landmarks\" array");
    LandmarkSet set;
    std::size_t index = 0;
    for (const auto& item : doc["landmarks"]) {
        const std::string at = "landmark " + std::to_string(index++);
        if (!item.is_object() || !item.contains("name") || !item["name"].is_string())
            throw Error(where, at + " has no \"name\" string");
        Landmark l;
        l.name = item["name"].get<std::string>();
        const auto& p = item.contains("position") ? item["position"] : nlohmann::json();
        if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
            throw Error(where, "landmark '" + l.name + "': \"position\" must be three numbers");
        for (int k = 0; k < 3; ++k) l.position[k] = p[k].get<double>();
        if (item.contains("vertex")) {
            if (!item["vertex"].is_number_integer() || item["vertex"].get<long>() < 0)
                throw Error(where, "landmark '" + l.name + "': \"vertex\" must be a non-negative integer");
            l.vertex = item["vertex"].get<long>();
        }
        set.landmarks.push_back(l);
    }
    validateLandmarks(set, where);
    return set;
}

nlohmann::json landmarksToJson(const LandmarkSet& set) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& l : set.landmarks) {
        nlohmann::json item{{"name", l.name}, {"position", {l.position[0], l.position[1], l.position[2]}}};
        if (l.vertex >= 0) item["vertex"] = l.vertex;
        if (const auto* d = findLandmarkDefinition(l.name)) item["description"] = d->description;
        list.push_back(item);
    }
    return nlohmann::json{{"landmarks", list}};
}

LandmarkSet readLandmarks(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, "cannot open landmark file");
    std::stringstream text;
    text << in.rdbuf();
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text.str());
    } catch (const nlohmann::json::exception& e) {
        throw Error(path, std::string("not valid JSON: ") + e.what());
    }
    return landmarksFromJson(doc, path);
}

void writeLandmarks(const std::string& path, const LandmarkSet& set) {
    writeFileAtomically(path, landmarksToJson(set).dump(2) + "\n");
}

}  // namespace parley::character
