#pragma once
// Landmarks: named points that tie a user's character to the model's template. Files are JSON,
//   {"landmarks": [{"name": "mouth_corner_left", "position": [x, y, z]}, ...]}
// with positions in the mesh's own coordinates and units; the template's file adds each
// landmark's "vertex". "left" and "right" are the character's own sides (a frontal view shows
// the character's left on the viewer's right).
#include <array>
#include <string>
#include <vector>

namespace parley::character {

struct Landmark {
    std::string name;
    std::array<double, 3> position{0, 0, 0};
    long vertex = -1;  // template landmarks: the vertex it sits on; -1 elsewhere
};

struct LandmarkSet {
    std::vector<Landmark> landmarks;

    const Landmark* find(const std::string& name) const;
    bool has(const std::string& name) const { return find(name) != nullptr; }
    // Adds or replaces the landmark of that name.
    void set(const Landmark& landmark);
    bool remove(const std::string& name);
};

// The documented landmark set, in the order a user is asked to place them.
struct LandmarkDefinition {
    const char* name;
    const char* description;
    bool guessSeed;      // one of the five a user places before Parley guesses the rest
    bool alignmentOnly;  // used for the rigid pre-alignment only (its depth differs between meshes)
};
const std::vector<LandmarkDefinition>& landmarkCatalogue();
const LandmarkDefinition* findLandmarkDefinition(const std::string& name);
std::vector<std::string> guessSeedNames();  // eye_left, eye_right, nose_tip, mouth corners

// Throws parley::Error naming the file: not JSON, no "landmarks" array, a landmark without a
// name or with a position that is not three finite numbers, duplicate names, unknown names.
LandmarkSet readLandmarks(const std::string& path);
void writeLandmarks(const std::string& path, const LandmarkSet& set);  // atomic
// Throws naming `where` for the same problems in an already parsed set.
void validateLandmarks(const LandmarkSet& set, const std::string& where);

}  // namespace parley::character
