#include "parley/character/CharacterFitter.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "FaceLandmarks.h"
#include "NonRigidIcp.h"
#include "PartClassifier.h"
#include "SurfaceBinder.h"
#include "SurfaceGeometry.h"
#include "TriangleBvh.h"
#include "parley/base/Error.h"
#include "parley/render/SoftwareRenderer.h"

namespace parley::character {
namespace {

Eigen::Vector3d toVector(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }

std::string formatLength(double value) {
    std::ostringstream s;
    s.precision(3);
    s << value;
    return s.str();
}

struct PreparedTarget {
    std::vector<Eigen::Vector3d> points;
    std::vector<std::uint32_t> triangles, triangleFace;
    double diagonal = 0;
};

PreparedTarget prepareTarget(const Mesh& target) {
    PreparedTarget t;
    if (target.vertexCount() == 0) throw Error("the character has no vertices");
    for (float c : target.positions)
        if (!std::isfinite(c)) throw Error("the character has a non-finite vertex coordinate");
    t.triangles = render::triangulate(target);
    if (t.triangles.empty()) throw Error("the character has no faces: a point cloud cannot be fitted or animated");
    for (std::uint32_t f = 0; f < target.faceCount(); ++f)
        for (std::uint32_t k = target.faceStart[f] + 2; k < target.faceStart[f + 1]; ++k) t.triangleFace.push_back(f);
    t.points = toPoints(target.positions);
    t.diagonal = boundingDiagonal(t.points);
    return t;
}

// Checks the landmarks against the rig and the target surface; returns the pairs (template
// vertex, target point) of every landmark both have.
std::vector<std::pair<const Landmark*, Eigen::Vector3d>> matchLandmarks(const LandmarkSet& placed, const SourceRig& rig,
                                                                        const PreparedTarget& target) {
    validateLandmarks(placed, "landmarks");
    std::vector<std::string> missing;
    for (const auto& seed : guessSeedNames())
        if (!placed.has(seed)) missing.push_back(seed);
    if (!missing.empty()) {
        std::string list;
        for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
        throw Error("too few landmarks: " + std::to_string(placed.landmarks.size()) +
                    " placed, and these of the five needed are missing: " + list);
    }
    const TriangleBvh surface(target.points, target.triangles);
    std::vector<std::pair<const Landmark*, Eigen::Vector3d>> pairs;
    for (const auto& l : placed.landmarks) {
        const Eigen::Vector3d p = toVector(l.position);
        const SurfacePoint hit = surface.closest(p);
        if (hit.distance > 0.02 * target.diagonal)
            throw Error("landmark '" + l.name + "' is off the character's surface (" + formatLength(hit.distance) +
                        " away, the character is " + formatLength(target.diagonal) + " across)");
        const Landmark* source = rig.landmarks.find(l.name);
        if (source) pairs.emplace_back(source, p);
    }
    return pairs;
}

// The similarity from the landmark pairs. Landmarks that no similarity can bring close (left and
// right swapped, a point on the wrong feature) are reported here, before any fitting.
Similarity alignTemplate(const std::vector<std::pair<const Landmark*, Eigen::Vector3d>>& pairs, double templateSize) {
    std::vector<Eigen::Vector3d> src, dst;
    for (const auto& [source, p] : pairs) {
        src.push_back(toVector(source->position));
        dst.push_back(p);
    }
    Similarity s = fitSimilarity(src, dst);  // not const: returned by move
    double worst = 0;
    std::string worstName;
    for (std::size_t i = 0; i < src.size(); ++i) {
        const double d = (s.apply(src[i]) - dst[i]).norm() / (s.scale * templateSize);
        if (d > worst) worst = d, worstName = pairs[i].first->name;
    }
    if (worst > 0.12)
        throw Error("the landmarks do not match the template's layout: '" + worstName + "' is " +
                    std::to_string(int(100 * worst)) + "% of the head's size from where the others put it " +
                    "(are left and right swapped, or is a landmark on the wrong feature?)");
    return s;
}

std::vector<Eigen::Vector3d> transformed(const std::vector<Eigen::Vector3d>& points, const Similarity& s) {
    std::vector<Eigen::Vector3d> out(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = s.apply(points[i]);
    return out;
}

IcpResult registerTemplate(const std::vector<Eigen::Vector3d>& aligned, const SourceRig& rig,
                           const std::vector<std::pair<const Landmark*, Eigen::Vector3d>>& pairs,
                           const PreparedTarget& target, const std::vector<bool>& skinTriangle,
                           const FitOptions& options, double faceSize, std::size_t stages, const Progress& progress) {
    const TriangleBvh skin(target.points, target.triangles, skinTriangle);
    const auto boundary = boundaryVertices(target.points.size(), target.triangles);
    IcpTarget icpTarget{&target.points, &target.triangles, &skin, &boundary};
    IcpSettings settings;
    settings.stiffness.assign(options.stiffness.begin(),
                              options.stiffness.begin() + std::min(stages, options.stiffness.size()));
    settings.landmarkWeight = options.landmarkWeight;
    settings.iterationsPerStage = options.iterationsPerStage;
    settings.normalAngleDegrees = options.normalAngleDegrees;
    settings.maxDistance = options.maxDistanceFraction * faceSize;
    std::vector<IcpLandmark> landmarks;
    for (const auto& [source, p] : pairs) {
        const LandmarkDefinition* d = findLandmarkDefinition(source->name);
        if (d && !d->alignmentOnly) landmarks.push_back({std::uint32_t(source->vertex), p});
    }
    return nonRigidIcp(aligned, rig.triangles, rig.fitWeight, landmarks, icpTarget, settings, progress);
}

// Residuals over the template vertices that found the character: the back of the template's
// head has nothing to match on a face mask, and that is no misfit.
FitReport makeReport(const SourceRig& rig, const IcpResult& icp, const PreparedTarget& target,
                     const std::vector<bool>& skinTriangle,
                     const std::vector<std::pair<const Landmark*, Eigen::Vector3d>>& pairs) {
    const auto& registered = icp.points;
    FitReport report;
    const TriangleBvh skin(target.points, target.triangles, skinTriangle);
    std::vector<double> sum(rig.regionNames.size(), 0.0), max(rig.regionNames.size(), 0.0);
    std::vector<std::size_t> count(rig.regionNames.size(), 0);
    for (std::size_t v = 0; v < registered.size(); ++v) {
        if (rig.fitWeight[v] <= 0) continue;
        if (!icp.matched[v]) {
            ++report.unmatched;
            continue;
        }
        const double d = skin.closest(registered[v]).distance;
        const std::size_t r = rig.region[v];
        sum[r] += d * d;
        max[r] = std::max(max[r], d);
        ++count[r];
    }
    for (std::size_t r = rig.regionNames.size(); r-- > 0;)
        if (count[r])
            report.regions.push_back({rig.regionNames[r], std::sqrt(sum[r] / double(count[r])), max[r], count[r]});
    double l2 = 0;
    std::size_t ln = 0;
    for (const auto& [source, p] : pairs) {
        const LandmarkDefinition* d = findLandmarkDefinition(source->name);
        if (d && d->alignmentOnly) continue;
        l2 += (registered[std::size_t(source->vertex)] - p).squaredNorm();
        ++ln;
    }
    report.landmarkRms = ln ? std::sqrt(l2 / double(ln)) : 0.0;
    return report;
}

// What fitting and guessing share: the target prepared, the landmarks matched, the template
// aligned by the similarity, and the character split into parts.
struct Alignment {
    PreparedTarget target;
    std::vector<std::pair<const Landmark*, Eigen::Vector3d>> pairs;
    Similarity similarity;
    std::vector<Eigen::Vector3d> aligned;
    double faceSize = 0;
    PartClassification parts;
};

Alignment align(const Mesh& targetMesh, const LandmarkSet& placed, const SourceRig& rig) {
    Alignment a;
    a.target = prepareTarget(targetMesh);
    a.pairs = matchLandmarks(placed, rig, a.target);
    const auto sourcePoints = toPoints(rig.templ.positions);
    const double templateSize = boundingDiagonal(sourcePoints);
    a.similarity = alignTemplate(a.pairs, templateSize);
    a.aligned = transformed(sourcePoints, a.similarity);
    a.faceSize = a.similarity.scale * templateSize;
    std::vector<Eigen::Vector3d> placedPoints;
    for (const auto& l : placed.landmarks) placedPoints.push_back(toVector(l.position));
    a.parts = classifyParts(targetMesh, a.target.points, a.target.triangles, a.target.triangleFace,
                            faceLandmarks(rig, a.aligned), placedPoints);
    return a;
}

}  // namespace

CharacterBinding fitCharacter(const Mesh& targetMesh, const LandmarkSet& targetLandmarks, const SourceRig& rig,
                              const FitOptions& options, const Progress& progress) {
    const auto start = std::chrono::steady_clock::now();
    progress.report(0.01, "aligning the template to the landmarks");
    const Alignment a = align(targetMesh, targetLandmarks, rig);
    const auto& [target, pairs, similarity, aligned, faceSize, parts] = a;

    const IcpResult icp = registerTemplate(aligned, rig, pairs, target, parts.skinTriangle, options, faceSize,
                                           options.stiffness.size(), progress.sub(0.05, 0.9));
    // A fit that lost the surface: most template vertices found nothing acceptable to snap to.
    if (icp.acceptedFraction < 0.3)
        throw Error(
            "the fit diverged: only " + std::to_string(int(100 * icp.acceptedFraction)) +
            "% of the template found the character's surface (check the landmarks' sides and the mesh's orientation)");

    progress.report(0.9, "binding the character's vertices");
    CharacterBinding binding;
    binding.target = targetMesh;
    binding.targetLandmarks = targetLandmarks;
    binding.sourceLandmarks = rig.landmarks;
    binding.sourceToTarget = similarity;
    binding.sourceRest = rig.templ.positions;
    binding.sourceTriangles = rig.triangles;
    binding.registered = toFloats(icp.points);
    binding.motion = parts.motion;
    binding.parts = parts.parts;
    binding.jawVertices = rig.jawVertices;
    BindSettings bind{options.falloffStart * faceSize, options.falloffEnd * faceSize};
    const auto residual =
        bindToSurface(target.points, target.triangles, parts.motion, rig, icp.points, bind, binding.bindings);

    binding.report = makeReport(rig, icp, target, parts.skinTriangle, pairs);
    binding.report.targetResidual = residual;
    binding.report.headSize = faceSize;
    binding.report.iterations = icp.iterations;
    for (const auto& r : binding.report.regions)
        if (!std::isfinite(r.rms) || r.rms > 0.1 * faceSize)
            throw Error("the fit diverged: the " + r.region + " lie " + formatLength(r.rms) +
                        " (RMS) from the character's surface, " + std::to_string(int(100 * r.rms / faceSize)) +
                        "% of its size");
    if (binding.report.landmarkRms > 0.08 * faceSize)
        throw Error("the fit diverged: the template's landmarks ended " + formatLength(binding.report.landmarkRms) +
                    " (RMS) from the placed ones; check that each landmark sits on its feature");
    binding.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    progress.report(1.0, "fitted");
    return binding;
}

LandmarkSet guessLandmarks(const Mesh& targetMesh, const LandmarkSet& placed, const SourceRig& rig) {
    const Alignment a = align(targetMesh, placed, rig);
    const auto& [target, pairs, similarity, aligned, faceSize, parts] = a;
    // Two stiff stages move the template as a near-rigid whole onto the skin: enough to put the
    // remaining landmarks near their features without the detail a full fit needs.
    const IcpResult icp =
        registerTemplate(aligned, rig, pairs, target, parts.skinTriangle, FitOptions{}, faceSize, 2, {});
    const TriangleBvh skin(target.points, target.triangles, parts.skinTriangle);
    LandmarkSet out = placed;
    for (const auto& l : rig.landmarks.landmarks) {
        if (out.has(l.name)) continue;
        const SurfacePoint hit = skin.closest(icp.points[std::size_t(l.vertex)]);
        Landmark guess;
        guess.name = l.name;
        for (int k = 0; k < 3; ++k) guess.position[k] = hit.point[k];
        out.landmarks.push_back(guess);
    }
    return out;
}

}  // namespace parley::character
