// parley-cli bench-character: how long fitting a large character takes, and what retargeting
// costs per frame against the animation's own compute, measured in the same run.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <Eigen/Geometry>

#include "CommandRegistry.h"
#include "ResourcePaths.h"
#include "parley/base/Error.h"
#include "parley/character/CharacterFitter.h"
#include "parley/character/MeshResampling.h"
#include "parley/model/Animator.h"
#include "parley/model/Trainer.h"

namespace {

using namespace parley;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// A character from the template: subdivided until it has more than `vertices`, decimated to
// that many, then carried into another frame (centimetres, Z-up, turned) as an imported mesh is.
Mesh largeCharacter(const Mesh& templ, std::size_t vertices, const character::Similarity& frame) {
    Mesh dense = templ;
    while (dense.vertexCount() < vertices) dense = character::subdivideMidpoints(dense).mesh;
    Mesh mesh = dense.vertexCount() > vertices ? character::decimateMesh(dense, vertices).mesh : dense;
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
        const Eigen::Vector3d p =
            frame.apply({mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]});
        for (int k = 0; k < 3; ++k) mesh.positions[3 * v + k] = float(p[k]);
    }
    return mesh;
}

int run(cli::Arguments& args) {
    const std::size_t vertices = std::size_t(args.atLeast("vertices", 50000, 1));
    const double seconds = args.positive("seconds", 10.0);
    const std::string modelPath = args.option("model", "");
    const int threads = args.threads();
    args.finish();
    if (vertices < 100 || vertices > 2000000) throw Error("--vertices must be between 100 and 2000000");
    if (seconds < 1 || seconds > 600) throw Error("--seconds must be between 1 and 600");
    model::setComputeThreads(threads);

    const model::Animator animator(modelPath.empty() ? cli::defaultModelPath() : modelPath);
    const Mesh& templ = animator.defaultTemplate();
    const character::SourceRig rig = character::sourceRigFor(templ);
    character::Similarity frame;
    frame.scale = 100;
    frame.rotation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Mesh target = largeCharacter(templ, vertices, frame);
    character::LandmarkSet landmarks;
    for (const auto& l : rig.landmarks.landmarks) {
        const Eigen::Vector3d p = frame.apply({l.position[0], l.position[1], l.position[2]});
        landmarks.landmarks.push_back({l.name, {p.x(), p.y(), p.z()}, -1});
    }

    auto start = Clock::now();
    const character::CharacterBinding binding = character::fitCharacter(target, landmarks, rig);
    const double fitSeconds = secondsSince(start);

    // The animation's own compute: a synthetic voice-like clip through encoder and decoder.
    AudioClip audio;
    audio.originalRate = 16000;
    audio.channels = 1;
    audio.mono16k.resize(std::size_t(seconds * 16000));
    for (std::size_t i = 0; i < audio.mono16k.size(); ++i) {
        const double t = double(i) / 16000;
        const double envelope = 0.5 + 0.5 * std::sin(2 * M_PI * 3 * t);
        audio.mono16k[i] = float(0.3 * envelope * (std::sin(2 * M_PI * 140 * t) + 0.5 * std::sin(2 * M_PI * 720 * t)));
    }
    audio.original = audio.mono16k;
    Mesh source = templ;
    source.positions = binding.sourceRest;
    animator.animate(audio, animator.neutralStyle(), source);  // warm-up
    start = Clock::now();
    const VertexSequence animation = animator.animate(audio, animator.neutralStyle(), source);
    const double animateSeconds = secondsSince(start);
    binding.transfer(animation);  // warm-up
    start = Clock::now();
    const VertexSequence retargeted = binding.transfer(animation);
    const double transferSeconds = secondsSince(start);

    char line[512];
    std::snprintf(line, sizeof line,
                  "character: %zu vertices, %zu faces; template %zu vertices\n"
                  "  fit:        %.2f s (%d iterations; goal under 30 s)\n"
                  "  animation:  %.3f s for %.0f s of audio (%zu frames at 30 fps, encoder + decoder)\n"
                  "  retarget:   %.3f s for the same frames, %.3f ms per frame = %.1f%% of the animation's compute "
                  "(goal under 5%%)\n",
                  target.vertexCount(), target.faceCount(), templ.vertexCount(), fitSeconds, binding.report.iterations,
                  animateSeconds, seconds, animation.frames, transferSeconds,
                  1000 * transferSeconds / double(retargeted.frames), 100 * transferSeconds / animateSeconds);
    std::cout << line;
    return 0;
}

const cli::RegisterCommand reg{
    {"bench-character", "time fitting a large character and retargeting onto it",
     "usage: parley-cli bench-character [--vertices N] [--seconds S] [--model CKPT] [--threads N]\n"
     "\n"
     "Makes a character of N vertices (default 50000) from the model's template (subdivided, then\n"
     "decimated; in centimetres and Z-up), fits it, and reports the fit's time and the cost of\n"
     "retargeting S seconds (default 10) of 30 fps animation against the animation's own compute.\n",
     run}};

}  // namespace
