#pragma once
// The procedural head: a latitude-longitude grid cast onto the head's distance field (see
// HeadShape), with two kinds of genuine openings cut along grid rows:
//  * the mouth: a slit whose upper and lower lip contours are separate vertex rows; between them
//    runs the oral cavity (a pocket behind the lips), so the surface stays closed and "lips
//    closed" is measurable as the distance between matching upper/lower midline vertices;
//  * the eyes: slits whose upper and lower lid margins are separate rows, with the visible
//    eyeball as a sheet between them that folds away when the lids close.
// Every speaker's head has the same vertex count and order; only positions differ.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "parley/base/Mesh.h"
#include "parley/base/RegionMask.h"
#include "parley/synth/HeadIdentity.h"
#include "parley/synth/Vec3.h"

namespace parley::synth {

enum class VertexPart : std::uint8_t { Skin, UpperLip, LowerLip, MouthCavity, UpperLid, LowerLid, Eyeball };

struct VertexInfo {
    VertexPart part = VertexPart::Skin;
    int column = 0;          // signed grid column: 0 on the midline, > 0 on the speaker's left
    double row = 0;          // grid row (fractional inside openings)
    int eye = 0;             // +1 left eye, -1 right eye, 0 none (lids, eyeball, eye-column skin)
    int mouthColumn = -1;    // index into HeadModel::upperLip/lowerLip for slit columns, else -1
    int rowsFromSlit = 0;    // mouth columns: rows above (> 0) or below (< 0) the lip line
    double cavityDepth = 0;  // 0 at the lip margin, 1 at the back of the mouth
    double upperness = 0;    // 1 above the lip line, 0 below, smooth beyond the mouth corners
};

struct HeadModel {
    HeadIdentity identity;
    Mesh mesh;               // triangles, positions in metres (FLAME/VOCASET units)
    std::vector<Vec3> rest;  // the same positions in centimetres, for the rig
    std::vector<VertexInfo> info;
    // Lip margins, one entry per mouth column from the right corner to the left one; the corners
    // are shared by both rows. upperLip[i] and lowerLip[i] coincide when the lips are closed.
    std::vector<std::uint32_t> upperLip, lowerLip;
    std::size_t lipMidline = 0;  // index into upperLip/lowerLip of the midline column
    // Lid margins per eye (0 = left, 1 = right), from the inner to the outer corner.
    std::array<std::vector<std::uint32_t>, 2> upperLid, lowerLid;
    std::array<Vec3, 2> eyeCenter;                           // cm
    double eyeRadius = 0;                                    // cm
    Vec3 jawHinge;                                           // cm, the jaw rotates about the x axis through it
    Vec3 mouthCenter, mouthCorner, browCenter, cheek, chin;  // cm, left side where sided
    int gridRows = 0, gridColumns = 0;
    int eyeRow = 0, mouthRow = 0;  // the grid rows the openings are cut along

    std::uint32_t upperLipMid() const { return upperLip[lipMidline]; }
    std::uint32_t lowerLipMid() const { return lowerLip[lipMidline]; }
};

HeadModel buildHead(const HeadIdentity& identity = {});

// Whether a mesh has the procedural head's topology (vertex count and faces; any speaker's
// positions): what the rigs, masks and landmarks built from HeadModel address.
bool hasHeadTopology(const Mesh& mesh);

// Region masks in the index-list form the metrics read: "lips", "upper" (forehead and eyes),
// "eyelids", "face", plus "eyes" (the eyeball sheets). Sorted ascending.
std::map<std::string, VertexIndices> headRegionMasks(const HeadModel& head);

}  // namespace parley::synth
