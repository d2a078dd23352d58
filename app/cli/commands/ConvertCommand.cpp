// `parley-cli convert IN OUT`: vertex sequences between .npy, .pc2, .mdd and OBJ sequences.
// Writes are atomic, and Ctrl-C cancels cleanly, so a failed or interrupted conversion never
// leaves a partial output behind.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "BlendShapeConvert.h"
#include "CommandRegistry.h"
#include "parley/base/Error.h"
#include "parley/base/MeshIO.h"
#include "parley/base/SequenceIO.h"

namespace parley::cli {
namespace {

std::atomic<bool> interrupted{false};
void onInterrupt(int) { interrupted.store(true); }

const char* formatName(SequenceFormat f) {
    switch (f) {
        case SequenceFormat::Npy: return "npy";
        case SequenceFormat::Pc2: return "pc2";
        case SequenceFormat::Mdd: return "mdd";
        case SequenceFormat::ObjSequence: return "OBJ sequence";
    }
    return "?";
}

std::size_t parseBound(const std::string& text, const std::string& spec) {
    if (text.empty()) return 0;
    std::size_t value = 0;
    for (char c : text) {
        if (c < '0' || c > '9' || value > 100000000)
            throw Error("option --frames expects A:B with frame numbers, got '" + spec + "'");
        value = value * 10 + std::size_t(c - '0');
    }
    return value;
}

// "A:B" (0-based, B exclusive), "A:" or ":B".
void parseFrames(const std::string& spec, std::size_t frames, SequenceWriteOptions& options) {
    const auto colon = spec.find(':');
    if (colon == std::string::npos) throw Error("option --frames expects A:B, got '" + spec + "'");
    const std::size_t first = parseBound(spec.substr(0, colon), spec);
    const bool openEnd = colon + 1 == spec.size();
    const std::size_t last = openEnd ? frames : parseBound(spec.substr(colon + 1), spec);
    if (last > frames)
        throw Error("option --frames " + spec + " reaches past the end: the input has " + std::to_string(frames) +
                    " frames (0 to " + std::to_string(frames ? frames - 1 : 0) +
                    "; A:B takes A up to, not including, B)");
    if (last <= first)
        throw Error("option --frames " + spec + " selects no frames (A:B needs A < B; the input has " +
                    std::to_string(frames) + " frames)");
    options.firstFrame = first;
    options.lastFrame = last;
}

int runConvert(Arguments& args) {
    {
        // Weights tables and glTF go through a model's W (BlendShapeConvert).
        Arguments peek = args;
        for (const char* name : {"template", "fps", "frames", "start-frame", "model", "character", "hubert"})
            peek.option(name);
        for (const char* name : {"quiet", "dense"}) peek.flag(name);
        const auto p = peek.positionals();
        if (p.size() == 2 && isBlendShapeConversion(p[0], p[1])) return runBlendShapeConvert(p[0], p[1], args);
    }
    const auto templatePath = args.option("template");
    const double fps = args.positive("fps", 0.0);
    const auto frames = args.option("frames");
    const double startFrame = args.number("start-frame", 0.0);
    const bool quiet = args.flag("quiet");
    const auto paths = args.positionals();
    args.finish();
    if (paths.size() != 2) throw Error("convert needs an input and an output (see --help)");
    if (!(fps >= 0) || fps > 1e6) throw Error("option --fps must be a positive frame rate");
    const std::string& in = paths[0];
    const std::string& out = paths[1];

    Mesh topology;
    if (templatePath) topology = readMesh(*templatePath);
    const std::size_t expected = templatePath ? topology.vertexCount() : 0;
    if (!templatePath && sequenceFormatFor(out) == SequenceFormat::ObjSequence)
        throw Error(out, "OBJ output needs the template's faces: pass --template MESH");
    if (templatePath && topology.faceCount() == 0 && sequenceFormatFor(out) == SequenceFormat::ObjSequence)
        throw Error(*templatePath, "has no faces, so OBJ frames made with it would be faceless (use a surface mesh)");

    VertexSequence sequence = readSequence(in, fps > 0 ? fps : 30.0, expected);
    SequenceWriteOptions options;
    options.fps = fps;
    options.startFrameNumber = startFrame;
    if (frames) parseFrames(*frames, sequence.frames, options);

    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    const Progress progress({}, &interrupted);
    writeSequence(out, sequence, templatePath ? &topology : nullptr, options, progress);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);

    if (!quiet) {
        const std::size_t written = (options.lastFrame ? options.lastFrame : sequence.frames) - options.firstFrame;
        char rate[32];
        std::snprintf(rate, sizeof rate, "%g", options.fps > 0 ? options.fps : sequence.fps);
        std::cout << "wrote " << out << " (" << formatName(sequenceFormatFor(out)) << "): " << written << " frames x "
                  << sequence.vertices << " vertices at " << rate << " fps\n";
    }
    return 0;
}

const RegisterCommand reg{{
    "convert",
    "convert vertex sequences between .npy, .pc2, .mdd and OBJ sequences",
    R"(usage: parley-cli convert IN OUT [--template MESH] [--fps F] [--frames A:B] [--start-frame N]

Converts a vertex sequence (a fixed mesh animated over time) between formats, chosen by path:
  X.npy   NumPy array; reads (T, 3N) or (T, N, 3), float32 or float64, either byte order,
          format 1-3; writes (T, 3N) little-endian float32, the layout of the 4D datasets
  X.pc2   Point Cache 2, little-endian (Blender Mesh Cache modifier, 3ds Max, Houdini)
  X.mdd   MDD, big-endian, with per-frame times (LightWave, Blender Mesh Cache modifier)
  OBJ     one .obj per frame: a folder (DIR), a pattern (DIR/face_####.obj or face_%04d.obj),
          or NAME.obj, meaning NAME_0001.obj, NAME_0002.obj, ... beside it. Reading takes every
          numbered .obj in order of its frame number; gaps are an error.

options:
  --template MESH   the neutral mesh (OBJ, PLY, OFF, STL). Required for OBJ output, whose
                    faces and UVs it supplies; when given, the input's vertex count must match.
  --fps F           frame rate of an input that stores none (.npy, .pc2, OBJ; default 30) and
                    of the output's frame times (.mdd). Frames are relabelled, not resampled.
  --frames A:B      write frames A to B-1 only (0-based; "A:" to the end, ":B" from the start)
  --start-frame N   PC2 start frame; OBJ files are numbered from N+1 (default 0: NAME_0001.obj)
  --quiet           print nothing on success

Blend shapes (through a model's W; see docs/blend-shapes.md):
  X.glb / X.gltf    output only: the template with one morph target per element of W and the
                    animation of their weights. From a vertex sequence, the weights are its
                    least-squares projection onto W; the residual RMS is reported.
  X.csv / X.json    weights table (time, one column per element e<index>_<region>): as output,
                    the projection's weights; as input, weights edited elsewhere, turned back into
                    .npy/.pc2/.mdd/OBJ or glTF (columns match by name or e<index> prefix)
  --model CKPT      the checkpoint whose W to use (default: the bundled model)
  --character CHAR  write caches and glTF on a fitted character's mesh (.parleychar)
  --dense           glTF: store every morph target densely
  --hubert DIR      HuBERT weights, for checkpoints with the hubert audio encoder

An existing output is replaced only once the new one is complete: on any error, or Ctrl-C, no
output file is left behind and a previous one is unchanged. Already existing OBJ frames of the
same name beyond the new sequence's end are removed, so the folder holds one sequence.

examples:
  parley-cli convert clip.npy clip.pc2 --fps 30
  parley-cli convert clip.npy frames/face_####.obj --template neutral.obj
  parley-cli convert capture/ clip.npy --fps 60 --frames 120:
  parley-cli convert clip.npy clip.glb --model CKPT       # any motion as W's blend shapes
  parley-cli convert edited.csv edited.pc2 --model CKPT   # edited weights back into a cache)",
    runConvert,
}};

}  // namespace
}  // namespace parley::cli
