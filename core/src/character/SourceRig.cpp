#include "parley/character/SourceRig.h"

#include <cmath>
#include <functional>
#include <limits>

#include "SurfaceGeometry.h"
#include "parley/base/Error.h"
#include "parley/render/SoftwareRenderer.h"
#include "parley/synth/ProceduralHead.h"

namespace parley::character {
namespace {

using synth::HeadModel;
using synth::VertexPart;

// The vertex among those accepted that is nearest to p (head.rest, centimetres).
std::uint32_t nearestVertex(const HeadModel& head, const synth::Vec3& p,
                            const std::function<bool(std::uint32_t)>& accept) {
    std::uint32_t best = 0;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::uint32_t v = 0; v < head.rest.size(); ++v) {
        if (!accept(v)) continue;
        const double d = synth::length(head.rest[v] - p);
        if (d < bestDistance) bestDistance = d, best = v;
    }
    return best;
}

// Landmark vertices of the procedural head, found from its construction (lip and lid margins,
// the grid rows and columns), so they hold for every speaker of that topology.
std::vector<std::pair<std::string, std::uint32_t>> headLandmarkVertices(const HeadModel& head) {
    const auto skin = [&](std::uint32_t v) { return head.info[v].part == VertexPart::Skin; };
    std::vector<std::pair<std::string, std::uint32_t>> out;
    const char* sideName[2] = {"left", "right"};
    for (int e = 0; e < 2; ++e) {
        const int eyeSign = e == 0 ? 1 : -1;
        synth::Vec3 centre;
        for (auto v : head.upperLid[e]) centre += head.rest[v];
        for (auto v : head.lowerLid[e]) centre += head.rest[v];
        centre = centre / double(head.upperLid[e].size() + head.lowerLid[e].size());
        out.emplace_back(std::string("eye_") + sideName[e], nearestVertex(head, centre, [&](std::uint32_t v) {
                             return head.info[v].part == VertexPart::Eyeball && head.info[v].eye == eyeSign;
                         }));
        out.emplace_back(std::string("eye_inner_") + sideName[e], head.upperLid[e].front());
        out.emplace_back(std::string("eye_outer_") + sideName[e], head.upperLid[e].back());
        const synth::Vec3 brow{eyeSign * head.browCenter.x, head.browCenter.y, head.browCenter.z};
        out.emplace_back(std::string("brow_") + sideName[e], nearestVertex(head, brow, skin));
    }
    std::uint32_t noseTip = 0;
    double front = -std::numeric_limits<double>::infinity();
    for (std::uint32_t v = 0; v < head.rest.size(); ++v) {
        const auto& info = head.info[v];
        if (skin(v) && info.column == 0 && info.row > head.eyeRow && info.row < head.mouthRow && head.rest[v].z > front)
            front = head.rest[v].z, noseTip = v;
    }
    out.emplace_back("nose_tip", noseTip);
    const auto gridVertex = [&](int column, int row) {
        for (std::uint32_t v = 0; v < head.rest.size(); ++v)
            if (skin(v) && head.info[v].column == column && head.info[v].row == row) return v;
        throw Error("procedural head: no skin vertex at grid column " + std::to_string(column) + ", row " +
                    std::to_string(row));
    };
    out.emplace_back("nose_bridge", gridVertex(0, head.eyeRow));
    out.emplace_back("forehead", gridVertex(0, head.eyeRow - 12));
    out.emplace_back("mouth_corner_left", head.upperLip.back());
    out.emplace_back("mouth_corner_right", head.upperLip.front());
    out.emplace_back("upper_lip_mid", head.upperLipMid());
    out.emplace_back("lower_lip_mid", head.lowerLipMid());
    out.emplace_back(
        "chin", nearestVertex(head, head.chin, [&](std::uint32_t v) { return skin(v) && head.info[v].column == 0; }));
    // The jaw angle: about 60 degrees round from the midline, halfway between mouth and chin rows.
    const int jawColumn = head.gridColumns / 2 * 2 / 3, jawRow = head.mouthRow + 6;
    out.emplace_back("jaw_left", gridVertex(jawColumn, jawRow));
    out.emplace_back("jaw_right", gridVertex(-jawColumn, jawRow));
    return out;
}

}  // namespace

bool isProceduralHeadTopology(const Mesh& templ) { return synth::hasHeadTopology(templ); }

SourceRig sourceRigFor(const Mesh& templ) {
    if (!isProceduralHeadTopology(templ))
        throw Error("the model's template (" + std::to_string(templ.vertexCount()) +
                    " vertices) is not Parley's procedural head: give the template's landmarks with their vertices "
                    "(--source-landmarks FILE)");
    const HeadModel head = synth::buildHead();
    SourceRig rig;
    rig.templ = templ;
    rig.triangles = render::triangulate(templ);
    rig.description = "Parley procedural head (" + std::to_string(templ.vertexCount()) + " vertices)";
    for (const auto& [name, vertex] : headLandmarkVertices(head)) {
        Landmark l;
        l.name = name;
        l.vertex = long(vertex);
        for (int k = 0; k < 3; ++k) l.position[k] = templ.positions[3 * vertex + k];
        rig.landmarks.landmarks.push_back(l);
    }
    const std::size_t n = head.rest.size();
    rig.fitWeight.assign(n, 1.f);
    rig.side.assign(n, OpeningSide::None);
    rig.region.assign(n, 0);
    rig.regionNames = {"rest of head", "face", "upper face", "eyelids", "lips"};
    const auto masks = synth::headRegionMasks(head);
    const char* regionMask[] = {nullptr, "face", "upper", "eyelids", "lips"};
    for (std::uint8_t r = 1; r < 5; ++r)
        for (auto v : masks.at(regionMask[r])) rig.region[v] = r;
    for (std::uint32_t v = 0; v < n; ++v) {
        const auto& info = head.info[v];
        // A character models the inside of its mouth and its eyeballs differently or not at all:
        // the template's cavity and eyeball sheets follow their neighbours instead.
        if (info.part == VertexPart::MouthCavity || info.part == VertexPart::Eyeball) rig.fitWeight[v] = 0.f;
        const bool nearMouth = std::abs(info.column) <= 13 && std::abs(info.row - head.mouthRow) <= 4;
        // The corners and the back of the cavity belong to both lips (upperness exactly 0.5).
        if ((info.part == VertexPart::UpperLip || info.part == VertexPart::LowerLip ||
             info.part == VertexPart::MouthCavity || nearMouth) &&
            info.upperness != 0.5)
            rig.side[v] = info.upperness > 0.5 ? OpeningSide::UpperLip : OpeningSide::LowerLip;
        if (info.eye != 0 && info.part != VertexPart::Eyeball)
            rig.side[v] = info.part == VertexPart::UpperLid || info.row < head.eyeRow ? OpeningSide::UpperLid
                                                                                      : OpeningSide::LowerLid;
        // The chin region moves with the mandible; the lower teeth follow its rigid motion.
        if (info.part == VertexPart::Skin && info.upperness < 0.05 && std::abs(info.column) <= 10 &&
            info.row >= head.mouthRow + 3 && info.row <= head.mouthRow + 11)
            rig.jawVertices.push_back(v);
    }
    return rig;
}

SourceRig sourceRigFromLandmarks(const Mesh& templ, const LandmarkSet& landmarks, const std::string& where) {
    validateLandmarks(landmarks, where);
    SourceRig rig;
    rig.templ = templ;
    rig.triangles = render::triangulate(templ);
    if (rig.triangles.empty()) throw Error(where, "the model's template has no faces");
    const std::size_t n = templ.vertexCount();
    rig.description = "template with " + std::to_string(n) + " vertices, landmarks from " + where;
    for (const auto& given : landmarks.landmarks) {
        if (given.vertex < 0 || std::size_t(given.vertex) >= n)
            throw Error(where, "landmark '" + given.name + "' needs a \"vertex\" below " + std::to_string(n));
        Landmark l = given;
        for (int k = 0; k < 3; ++k) l.position[k] = templ.positions[3 * given.vertex + k];
        rig.landmarks.landmarks.push_back(l);
    }
    for (const auto& seed : guessSeedNames())
        if (!rig.landmarks.has(seed)) throw Error(where, "the template's landmarks must include '" + seed + "'");
    rig.fitWeight.assign(n, 1.f);
    rig.side.assign(n, OpeningSide::None);
    rig.regionNames = {"template"};
    rig.region.assign(n, 0);
    if (const Landmark* chin = rig.landmarks.find("chin")) {
        const auto points = toPoints(templ.positions);
        const auto* l = rig.landmarks.find("mouth_corner_left");
        const auto* r = rig.landmarks.find("mouth_corner_right");
        const double radius = 0.6 * (points[l->vertex] - points[r->vertex]).norm();
        for (std::uint32_t v = 0; v < n; ++v)
            if ((points[v] - points[chin->vertex]).norm() < radius) rig.jawVertices.push_back(v);
    }
    return rig;
}

}  // namespace parley::character
