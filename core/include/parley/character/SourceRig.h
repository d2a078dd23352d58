#pragma once
// What fitting needs to know about a model's template beyond its mesh: where its landmarks are,
// which vertices the closest-point term may pull (not the inside of the mouth or the eyeball
// sheets, which a character models differently or not at all), which side of the lip and lid
// lines each vertex is on (so a character's upper lip binds to the template's upper lip even where
// the closed lips touch), and which vertices carry the jaw.
#include <cstdint>
#include <string>
#include <vector>

#include "parley/base/Mesh.h"
#include "parley/character/Landmarks.h"

namespace parley::character {

// Which side of an opening a template vertex is on: openings close, so a character vertex there
// must bind to a triangle of its own side.
enum class OpeningSide : std::uint8_t { None = 0, UpperLip, LowerLip, UpperLid, LowerLid };

struct SourceRig {
    Mesh templ;                              // the model's template (its positions, its units)
    std::vector<std::uint32_t> triangles;    // fan-triangulated faces of templ
    LandmarkSet landmarks;                   // every landmark with its vertex
    std::vector<float> fitWeight;            // per vertex, 0..1: weight of the closest-point term
    std::vector<OpeningSide> side;           // per vertex
    std::vector<std::uint32_t> jawVertices;  // the chin region whose rigid motion the lower teeth follow
    std::vector<std::string> regionNames;    // for the fit report
    std::vector<std::uint8_t> region;        // per vertex, index into regionNames
    std::string description;                 // e.g. "Parley procedural head (5336 vertices)"

    std::size_t vertexCount() const { return templ.vertexCount(); }
};

// The rig of a template in the procedural head's topology (the bundled model's), with its
// positions (any speaker of the synthetic corpus). Throws parley::Error when the template is not
// in that topology and no landmark file is given.
SourceRig sourceRigFor(const Mesh& templ);
bool isProceduralHeadTopology(const Mesh& templ);
// Any other topology (e.g. FLAME): landmarks from a file whose entries name their "vertex"; all
// vertices are pulled equally, no opening sides, jaw vertices around the chin landmark.
SourceRig sourceRigFromLandmarks(const Mesh& templ, const LandmarkSet& landmarks, const std::string& where);

}  // namespace parley::character
