// parley-cli character: fit a user's own head mesh to a model's template and save the binding
// that `animate --character` retargets through.
#include <iomanip>
#include <iostream>
#include <optional>

#include "CommandRegistry.h"
#include "ResourcePaths.h"
#include "TerminalProgress.h"
#include "parley/base/Error.h"
#include "parley/base/MeshIO.h"
#include "parley/character/CharacterFile.h"
#include "parley/character/CharacterFitter.h"
#include "parley/character/CharacterPictures.h"
#include "parley/model/Animator.h"
#include "parley/render/Png.h"

namespace {

using namespace parley;

const char* kUsage = R"(usage: parley-cli character SUBVERB [options]

Fits your own character (any head mesh: its own vertex count and order, UVs, separate eyes and
teeth, any units and orientation) to a model's template, so `animate --character` can drive it.

  landmarks --out FILE.json [--picture PNG]
        the template's landmarks (name, description, position and vertex) to place on your mesh;
        the picture shows them on the template (red: the five to place first)
  guess --target MESH --landmarks FIVE.json --out ALL.json [--picture PNG]
        from eye_left, eye_right, nose_tip, mouth_corner_left and mouth_corner_right on your
        mesh, a first guess of all the others (check and move them before fitting)
  fit --target MESH --landmarks FILE.json --out CHAR.parleychar [--picture PNG]
        aligns the template by the landmarks, registers it onto your mesh (non-rigid ICP) and
        binds every vertex; prints the fit's residual per region. Ctrl-C cancels; on any error
        an existing CHAR.parleychar is left as it was
  info CHAR.parleychar
        what a binding holds: parts, how each moves, the fit report

common options:
  --model CKPT              the model whose template to fit (default: the bundled model)
  --source-landmarks FILE   the template's landmarks with their "vertex", for a model whose
                            template is not Parley's procedural head (e.g. FLAME)
  --hubert DIR|FILE         HuBERT weights, for checkpoints with the hubert audio encoder
  --quiet                   no progress output

Meshes: .obj .ply .off .stl, and .fbx .gltf .glb .dae through assimp. Landmark files are JSON:
{"landmarks": [{"name": "mouth_corner_left", "position": [x, y, z]}, ...]} in the mesh's own
coordinates; "left" is the character's own left.

example:
  parley-cli character landmarks --out template-landmarks.json --picture landmarks.png
  parley-cli character guess --target head.fbx --landmarks five.json --out all.json
  parley-cli character fit --target head.fbx --landmarks all.json --out head.parleychar
  parley-cli animate --audio line.wav --character head.parleychar --out frames/)";

struct ModelTemplate {
    Mesh templ;
    std::string fingerprint;
};

ModelTemplate loadTemplate(cli::Arguments& args) {
    const std::string modelPath = args.option("model", "");
    const std::string hubert = args.option("hubert", "");
    const model::Animator animator(modelPath.empty() ? cli::defaultModelPath() : modelPath, hubert);
    return {animator.defaultTemplate(), animator.info().topologyFingerprint};
}

character::SourceRig loadRig(const Mesh& templ, const std::optional<std::string>& sourceLandmarks) {
    if (sourceLandmarks)
        return character::sourceRigFromLandmarks(templ, character::readLandmarks(*sourceLandmarks), *sourceLandmarks);
    return character::sourceRigFor(templ);
}

void printReport(const character::CharacterBinding& b) {
    const auto& r = b.report;
    std::cout << "fit: " << r.iterations << " iterations in " << std::fixed << std::setprecision(1) << r.seconds
              << " s; face size " << std::setprecision(4) << r.headSize << " (character units)\n";
    std::cout << "residual (template to character surface):\n";
    for (const auto& g : r.regions)
        std::cout << "  " << std::left << std::setw(14) << g.region << std::right << " rms " << std::setw(9) << g.rms
                  << "  max " << std::setw(9) << g.max << "  (" << std::setprecision(2) << 100 * g.rms / r.headSize
                  << "% rms)" << std::setprecision(4) << "\n";
    std::cout << "landmarks: rms " << r.landmarkRms << "\n";
    if (r.unmatched > 0)
        std::cout << "template vertices with nothing to fit on the character: " << r.unmatched
                  << " (they follow their neighbours; the back of the head of a face mask, say)\n";
    std::cout << "parts:\n";
    for (const auto& p : b.parts)
        std::cout << "  " << p.name << " (" << p.vertices << " vertices): " << character::partMotionName(p.motion)
                  << ", " << p.reason << "\n";
    std::cout << std::defaultfloat;
}

int runLandmarks(cli::Arguments& args) {
    const std::string out = args.required("out");
    const auto picture = args.option("picture");
    const auto sourceLandmarks = args.option("source-landmarks");
    const ModelTemplate model = loadTemplate(args);
    args.flag("quiet");
    args.finish();
    const auto rig = loadRig(model.templ, sourceLandmarks);
    character::writeLandmarks(out, rig.landmarks);
    std::cout << "wrote " << out << ": " << rig.landmarks.landmarks.size() << " landmarks of " << rig.description
              << "\n";
    for (const auto& l : rig.landmarks.landmarks) {
        const auto* d = character::findLandmarkDefinition(l.name);
        std::cout << "  " << std::left << std::setw(20) << l.name << std::right << " vertex " << std::setw(5)
                  << l.vertex << "  " << (d ? d->description : "") << (d && d->guessSeed ? "  [place first]" : "")
                  << "\n";
    }
    if (picture) {
        render::writePng(*picture, character::renderLandmarks(model.templ, rig.landmarks, {}, 640, 720));
        std::cout << "wrote " << *picture << "\n";
    }
    return 0;
}

// What guess and fit both take: the character, its landmarks, the output, the template's rig.
struct TargetJob {
    std::string targetPath, landmarksPath, out;
    std::optional<std::string> picture;
    bool quiet = false;
    ModelTemplate model;
    character::SourceRig rig;
    Mesh target;
    character::LandmarkSet landmarks;
};

TargetJob readTargetJob(cli::Arguments& args) {
    TargetJob job;
    job.targetPath = args.required("target");
    job.landmarksPath = args.required("landmarks");
    job.out = args.required("out");
    job.picture = args.option("picture");
    const auto sourceLandmarks = args.option("source-landmarks");
    job.quiet = args.flag("quiet");
    job.model = loadTemplate(args);
    args.finish();
    job.rig = loadRig(job.model.templ, sourceLandmarks);
    job.target = readMesh(job.targetPath);  // a faceless one is refused by the fit, naming the file
    job.landmarks = character::readLandmarks(job.landmarksPath);
    return job;
}

int runGuess(cli::Arguments& args) {
    const TargetJob job = readTargetJob(args);
    const auto& [targetPath, landmarksPath, out, picture, quiet, model, rig, target, landmarks] = job;
    character::LandmarkSet guessed;
    try {
        guessed = character::guessLandmarks(target, landmarks, rig);
    } catch (const Cancelled&) {
        throw;
    } catch (const Error& e) {
        throw Error(targetPath, e.what());
    }
    character::writeLandmarks(out, guessed);
    std::cout << "wrote " << out << ": " << guessed.landmarks.size()
              << " landmarks (check the guessed ones before fitting)\n";
    if (picture) {
        // Frontal through a similarity from the seeds.
        std::vector<Eigen::Vector3d> src, dst;
        for (const auto& l : guessed.landmarks)
            if (const auto* s = rig.landmarks.find(l.name)) {
                src.push_back({l.position[0], l.position[1], l.position[2]});
                dst.push_back({s->position[0], s->position[1], s->position[2]});
            }
        render::writePng(*picture,
                         character::renderLandmarks(target, guessed, character::fitSimilarity(src, dst), 640, 720));
        std::cout << "wrote " << *picture << "\n";
    }
    return 0;
}

int runFit(cli::Arguments& args) {
    const TargetJob job = readTargetJob(args);
    const auto& [targetPath, landmarksPath, out, picture, quiet, model, rig, target, landmarks] = job;
    character::CharacterBinding binding;
    {
        cli::TerminalProgress progress("fitting " + targetPath, quiet);
        try {
            binding = character::fitCharacter(target, landmarks, rig, {}, progress.progress());
        } catch (const Cancelled&) {
            throw;
        } catch (const Error& e) {
            throw Error(targetPath, e.what());
        }
    }
    binding.modelFingerprint = model.fingerprint;
    character::writeCharacter(out, binding);
    printReport(binding);
    std::cout << "wrote " << out << ": " << binding.targetVertexCount() << " character vertices bound to a "
              << binding.sourceVertexCount() << "-vertex template\n";
    if (picture) {
        render::writePng(*picture, character::renderFitSheet(binding, 480, 540));
        std::cout << "wrote " << *picture << " (landmarks | fitted template | residual, red at 2% of the face size)\n";
    }
    return 0;
}

int runInfo(cli::Arguments& args) {
    const auto files = args.positionals();
    args.finish();
    if (files.size() != 1) throw Error("character info takes one .parleychar file");
    const auto binding = character::readCharacter(files.front());
    std::cout << files.front() << ": " << binding.targetVertexCount() << " vertices, " << binding.target.faceCount()
              << " faces" << (binding.target.hasUvs() ? ", UVs" : "") << ", " << binding.target.groupNames.size()
              << " groups; template of " << binding.sourceVertexCount() << " vertices"
              << (binding.modelFingerprint.empty() ? "" : " (model topology " + binding.modelFingerprint + ")") << "\n";
    std::cout << "scale " << binding.sourceToTarget.scale << " character units per template unit\n";
    printReport(binding);
    return 0;
}

int run(cli::Arguments& args) {
    const std::string sub = args.subcommand();
    if (sub == "landmarks") return runLandmarks(args);
    if (sub == "guess") return runGuess(args);
    if (sub == "fit") return runFit(args);
    if (sub == "info") return runInfo(args);
    throw Error(sub.empty() ? "character needs a sub-verb: landmarks, guess, fit or info (see --help)"
                            : "unknown sub-verb '" + sub + "' (use landmarks, guess, fit or info)");
}

const cli::RegisterCommand reg{
    {"character", "fit your own head mesh to the model (landmarks, guess, fit, info)", kUsage, run}};

}  // namespace
