#include "parley/speech/LipGeometry.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "parley/base/Error.h"
#include "parley/synth/ProceduralHead.h"

namespace parley::speech {

namespace {

// The skin vertex nearest a point of the head's construction (cm, rest pose).
std::uint32_t nearestSkinVertex(const synth::HeadModel& head, const synth::Vec3& point) {
    std::uint32_t best = 0;
    double bestDistance = std::numeric_limits<double>::max();
    for (std::uint32_t v = 0; v < head.rest.size(); ++v) {
        if (head.info[v].part != synth::VertexPart::Skin) continue;
        const synth::Vec3 d = head.rest[v] - point;
        const double distance = dot(d, d);
        if (distance < bestDistance) bestDistance = distance, best = v;
    }
    return best;
}

double distance(const float* positions, std::uint32_t a, std::uint32_t b) {
    const float* p = positions + 3 * std::size_t(a);
    const float* q = positions + 3 * std::size_t(b);
    return std::sqrt(double(p[0] - q[0]) * (p[0] - q[0]) + double(p[1] - q[1]) * (p[1] - q[1]) +
                     double(p[2] - q[2]) * (p[2] - q[2]));
}

void check(std::size_t vertices, const LipGeometry& g) {
    if (g.vertexCount && vertices != g.vertexCount)
        throw Error("the lip geometry is for a topology of " + std::to_string(g.vertexCount) +
                    " vertices, the sequence has " + std::to_string(vertices) +
                    " (give the lip vertices of this topology)");
    for (std::uint32_t v : {g.upperLip, g.lowerLip, g.leftCorner, g.rightCorner, g.chin, g.skullAnchor})
        if (v >= vertices)
            throw Error("lip geometry vertex " + std::to_string(v) + " is out of range for " +
                        std::to_string(vertices) + " vertices");
}

void measureFrame(const float* positions, const LipGeometry& g, LipTracks& out) {
    out.gap.push_back(distance(positions, g.upperLip, g.lowerLip));
    out.width.push_back(distance(positions, g.leftCorner, g.rightCorner));
    out.jaw.push_back(distance(positions, g.chin, g.skullAnchor));
}

}  // namespace

LipGeometry proceduralHeadLipGeometry() {
    // Every identity has the same topology and construction, so the default head's indices
    // hold for every synthetic speaker and for the bundled model's template.
    static const LipGeometry geometry = [] {
        const synth::HeadModel head = synth::buildHead();
        LipGeometry g;
        g.upperLip = head.upperLipMid();
        g.lowerLip = head.lowerLipMid();
        g.rightCorner = head.upperLip.front();
        g.leftCorner = head.upperLip.back();
        g.chin = nearestSkinVertex(head, head.chin);
        // The nose bridge, a third of the way from the brow centre down to the mouth: below the
        // brows' reach and above the upper lip's.
        g.skullAnchor = nearestSkinVertex(head, head.browCenter + (head.mouthCenter - head.browCenter) * (1.0 / 3.0));
        g.vertexCount = head.rest.size();
        return g;
    }();
    return geometry;
}

LipGeometry parseLipGeometry(const std::string& text) {
    std::string s = text;
    for (char& c : s)
        if (c == ',') c = ' ';
    std::istringstream in(s);
    std::vector<long> v;
    for (std::string token; in >> token;) {
        char* end = nullptr;
        const long x = std::strtol(token.c_str(), &end, 10);
        if (!end || *end != '\0' || x < 0) throw Error("lip vertices: '" + token + "' is not a vertex index");
        v.push_back(x);
    }
    if (v.size() != 6)
        throw Error("lip vertices: expected six indices UPPER,LOWER,LEFT_CORNER,RIGHT_CORNER,CHIN,SKULL_ANCHOR, got " +
                    std::to_string(v.size()));
    LipGeometry g;
    g.upperLip = std::uint32_t(v[0]), g.lowerLip = std::uint32_t(v[1]);
    g.leftCorner = std::uint32_t(v[2]), g.rightCorner = std::uint32_t(v[3]);
    g.chin = std::uint32_t(v[4]), g.skullAnchor = std::uint32_t(v[5]);
    return g;
}

LipTracks measureLips(const VertexSequence& sequence, const LipGeometry& geometry) {
    check(sequence.vertices, geometry);
    LipTracks out;
    out.fps = sequence.fps;
    for (std::size_t t = 0; t < sequence.frames; ++t) measureFrame(sequence.frame(t), geometry, out);
    return out;
}

LipTracks measureLips(const std::vector<float>& positions, const LipGeometry& geometry) {
    check(positions.size() / 3, geometry);
    LipTracks out;
    measureFrame(positions.data(), geometry, out);
    return out;
}

}  // namespace parley::speech
