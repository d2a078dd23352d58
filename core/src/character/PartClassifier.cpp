#include "PartClassifier.h"

#include <algorithm>
#include <cctype>
#include <map>

#include "SurfaceGeometry.h"
#include "TriangleBvh.h"

namespace parley::character {
namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

bool contains(const std::string& s, std::initializer_list<const char*> words) {
    for (const char* w : words)
        if (s.find(w) != std::string::npos) return true;
    return false;
}

enum class Kind { Surface, Eyeball, Teeth, UpperTeeth, LowerTeeth, Tongue };

// What a part's name says it is, if anything.
bool kindFromName(const std::string& name, Kind& kind) {
    const std::string n = lower(name);
    if (contains(n, {"tongue"})) return kind = Kind::Tongue, true;
    if (contains(n, {"teeth", "tooth", "gum", "denture"})) {
        if (contains(n, {"lower", "bottom", "low", "jaw", "mandib", "_bot", "_dn"})) kind = Kind::LowerTeeth;
        else if (contains(n, {"upper", "top", "_up", "maxill"})) kind = Kind::UpperTeeth;
        else kind = Kind::Teeth;
        return true;
    }
    if (contains(n, {"eye", "cornea", "iris", "pupil", "sclera"}) &&
        !contains(n, {"lash", "brow", "lid", "shadow", "occlusion", "tear"}))
        return kind = Kind::Eyeball, true;
    return false;
}

}  // namespace

PartClassification classifyParts(const Mesh& target, const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<std::uint32_t>& triangles,
                                 const std::vector<std::uint32_t>& triangleFace, const FaceLandmarks& face,
                                 const std::vector<Eigen::Vector3d>& landmarkPoints) {
    const std::size_t n = points.size();
    std::size_t count = 0;
    const auto component = connectedComponents(n, triangles, &count);

    // The skin: the component most landmarks lie on (the largest on a tie).
    std::vector<std::size_t> landmarkVotes(count, 0);
    {
        const TriangleBvh all(points, triangles);
        for (const auto& p : landmarkPoints) {
            const SurfacePoint hit = all.closest(p);
            if (hit.found()) ++landmarkVotes[component[triangles[3 * hit.triangle]]];
        }
    }
    const std::size_t skin =
        std::size_t(std::max_element(landmarkVotes.begin(), landmarkVotes.end()) - landmarkVotes.begin());

    std::vector<std::vector<std::uint32_t>> members(count);
    for (std::uint32_t v = 0; v < n; ++v) members[component[v]].push_back(v);
    // Each component's most common group name.
    std::vector<std::map<std::uint32_t, std::size_t>> groupVotes(count);
    if (target.hasGroups())
        for (std::size_t t = 0; t < triangles.size() / 3; ++t)
            ++groupVotes[component[triangles[3 * t]]][target.faceGroup[triangleFace[t]]];

    PartClassification out;
    out.motion.assign(n, PartMotion::Surface);
    out.skinTriangle.assign(triangles.size() / 3, false);
    for (std::size_t t = 0; t < triangles.size() / 3; ++t) out.skinTriangle[t] = component[triangles[3 * t]] == skin;

    const Eigen::Vector3d mouthCentre = 0.5 * (face.mouthLeft + face.mouthRight);
    for (std::size_t c = 0; c < count; ++c) {
        TargetPart part;
        part.vertices = members[c].size();
        if (!groupVotes[c].empty()) {
            const auto best = std::max_element(groupVotes[c].begin(), groupVotes[c].end(),
                                               [](const auto& a, const auto& b) { return a.second < b.second; });
            part.name = target.groupNames[best->first];
        }
        if (part.name.empty()) part.name = c == skin ? "skin" : "part " + std::to_string(c);
        Kind kind = Kind::Surface;
        if (c == skin) {
            part.reason = "holds the landmarks";
        } else if (kindFromName(part.name, kind)) {
            part.reason = "named '" + part.name + "'";
        } else if (members[c].size() >= 4) {
            Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
            for (auto v : members[c]) centroid += points[v];
            centroid /= double(members[c].size());
            const double size = boundingDiagonal(points, members[c]);
            for (int e = 0; e < 2 && kind == Kind::Surface; ++e)
                if ((centroid - face.eye[e]).norm() < 1.2 * face.eyeWidth && size < 2.5 * face.eyeWidth) {
                    kind = Kind::Eyeball;
                    part.reason = std::string("an eyeball behind the ") + (e == 0 ? "left" : "right") + " eye";
                }
            const Eigen::Vector3d rel = centroid - mouthCentre;
            if (kind == Kind::Surface && std::abs(rel.dot(face.axes.left)) < 0.75 * face.mouthWidth &&
                std::abs(rel.dot(face.axes.up)) < 0.6 * face.mouthWidth && rel.dot(face.axes.forward) < 0 &&
                rel.dot(face.axes.forward) > -1.5 * face.mouthWidth && size < 2.5 * face.mouthWidth) {
                kind = Kind::Teeth;
                part.reason = "inside the mouth";
            }
        }
        if (part.reason.empty()) part.reason = "follows the skin";
        for (auto v : members[c]) {
            PartMotion m = PartMotion::Surface;
            switch (kind) {
                case Kind::Eyeball:
                case Kind::UpperTeeth: m = PartMotion::Head; break;
                case Kind::LowerTeeth:
                case Kind::Tongue: m = PartMotion::Jaw; break;
                // Upper and lower teeth in one object: split at the lip line.
                case Kind::Teeth: m = face.lips.height(points[v]) < 0 ? PartMotion::Jaw : PartMotion::Head; break;
                case Kind::Surface: break;
            }
            out.motion[v] = m;
        }
        part.motion = kind == Kind::Surface ? PartMotion::Surface : out.motion[members[c].front()];
        if (kind == Kind::Teeth) part.reason += ": below the lip line follows the jaw, above stays with the head";
        out.parts.push_back(part);
    }
    return out;
}

}  // namespace parley::character
