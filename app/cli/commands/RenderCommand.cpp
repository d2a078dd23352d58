// parley-cli render: draws a mesh, a frame of a vertex sequence, or the procedural head's visemes
// to a PNG with Parley's CPU rasteriser (no GL, no display needed).
#include <cstdio>
#include <iostream>
#include <sstream>

#include "CommandRegistry.h"
#include "parley/base/Error.h"
#include "parley/base/MeshIO.h"
#include "parley/base/Npy.h"
#include "parley/base/RegionMask.h"
#include "parley/base/SequenceIO.h"
#include "parley/character/CharacterFile.h"
#include "parley/character/CharacterPictures.h"
#include "parley/render/Png.h"
#include "parley/render/SoftwareRenderer.h"
#include "parley/synth/FaceRig.h"
#include "parley/synth/HeadAppearance.h"
#include "parley/synth/ProceduralHead.h"
#include "parley/synth/VisemeSheet.h"

namespace {

using namespace parley;

const char* kUsage = R"(usage: parley-cli render (--template MESH | --head | --character CHAR) --out PNG [options]

Renders a mesh to a PNG with Parley's offscreen software rasteriser (z-buffer, smooth
shading, supersampled); no GPU or display is needed.

  --template MESH     a mesh file (.obj .ply .off .stl .fbx .gltf .glb .dae) to draw
  --head              the procedural head (the synthetic corpus' neutral speaker), coloured
  --character CHAR    a fitted character (.parleychar, see `parley-cli character`), turned to
                      face the camera whatever its orientation; with --sequence, a frame of its
                      animation (as `animate --character` writes it)
  --sequence FILE     a vertex sequence (.npy .pc2 .mdd or OBJ sequence) with the template's
                      topology; draws one frame of it instead of the template's positions
  --frame N           the frame of --sequence to draw (default 0)
  --controls LIST     --head only: rig controls, e.g. "jawOpen=0.8,smile=0.5" (see below)
  --visemes           --head only: a contact sheet of visemes (neutral, /a/, /u/, /m/, /f/,
                      smile + brow raise, blink) instead of one image
  --heat FILE         colour the vertices by per-vertex values: an index-list/number text
                      file (one value per vertex, comma or whitespace separated) or a .npy
                      of N values; blue = low, red = high
  --size WxH          image size in pixels (default 512x512; per tile for --visemes)
  --yaw DEG           turn the head/mesh about the vertical axis (default 0 = frontal)
  --out PNG           the image to write (atomically)

Rig controls: jawOpen lipRound lipStretch lipPress lowerLipTuck upperLipRaise smile
browRaise browFrown blinkLeft blinkRight cheekPuff mouthAsymmetry jawSideways.

examples:
  parley-cli render --head --visemes --size 320x360 --out docs/synthetic-head-visemes.png
  parley-cli render --template corpus/templates/Speaker01.obj --sequence \
      corpus/vertices_npy/Speaker01_sentence01.npy --frame 40 --out frame.png)";

std::pair<int, int> parseSize(const std::string& text) {
    int w = 0, h = 0;
    char x = 0;
    std::istringstream in(text);
    if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || w <= 0 || h <= 0 || w > 8192 || h > 8192)
        throw Error("option --size expects WIDTHxHEIGHT (e.g. 640x480), got '" + text + "'");
    return {w, h};
}

std::vector<float> readHeat(const std::string& path, std::size_t vertices) {
    std::vector<float> values;
    if (path.size() > 4 && path.substr(path.size() - 4) == ".npy") {
        values = readNpy(path).data;
    } else {
        std::FILE* f = std::fopen(path.c_str(), "r");
        if (!f) throw Error(path, "cannot open for reading");
        std::string text;
        char buf[4096];
        for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
        std::fclose(f);
        for (char& c : text)
            if (c == ',') c = ' ';
        std::istringstream in(text);
        float v;
        while (in >> v) values.push_back(v);
        if (!in.eof()) throw Error(path, "expected numbers separated by commas or whitespace");
    }
    if (values.size() != vertices)
        throw Error(path, "has " + std::to_string(values.size()) + " values but the mesh has " +
                              std::to_string(vertices) + " vertices");
    return values;
}

int run(cli::Arguments& args) {
    const auto templatePath = args.option("template");
    const auto characterPath = args.option("character");
    const bool useHead = args.flag("head");
    const auto sequencePath = args.option("sequence");
    const long frame = args.integer("frame", 0);
    const auto controlText = args.option("controls");
    const bool visemes = args.flag("visemes");
    const auto heatPath = args.option("heat");
    const auto [width, height] = parseSize(args.option("size", "512x512"));
    const double yaw = args.number("yaw", 0.0);
    const std::string out = args.required("out");
    args.finish();
    if (int(useHead) + int(bool(templatePath)) + int(bool(characterPath)) != 1)
        throw Error("give exactly one of --template MESH, --head or --character CHAR");
    if (characterPath) {
        if (controlText || visemes || heatPath)
            throw Error("--controls, --visemes and --heat do not apply to --character");
        const auto binding = character::readCharacter(*characterPath);
        std::vector<float> positions = binding.target.positions;
        if (sequencePath) {
            const VertexSequence seq = readSequence(*sequencePath, 30.0, binding.targetVertexCount());
            if (frame < 0 || std::size_t(frame) >= seq.frames)
                throw Error(*sequencePath,
                            "has " + std::to_string(seq.frames) + " frames, no frame " + std::to_string(frame));
            positions.assign(seq.frame(frame), seq.frame(frame) + 3 * seq.vertices);
        }
        render::writePng(out, character::renderCharacter(binding, positions.data(), width, height, yaw));
        std::cout << "wrote " << out << " (" << width << "x" << height << ")\n";
        return 0;
    }
    if ((controlText || visemes) && !useHead) throw Error("--controls and --visemes need --head");

    if (visemes) {
        const synth::HeadModel head = synth::buildHead();
        render::writePng(out, synth::renderVisemeSheet(head, width, height));
        std::cout << "wrote " << out << "\n";
        return 0;
    }

    Mesh mesh;
    synth::HeadModel head;
    if (useHead) {
        head = synth::buildHead();
        mesh = head.mesh;
    } else {
        mesh = readMesh(*templatePath);
    }
    std::vector<float> positions = mesh.positions;
    if (controlText) {
        const synth::FaceRig rig(head);
        positions = rig.evaluate(synth::parseRigControls(*controlText));
    }
    if (sequencePath) {
        const VertexSequence seq = readSequence(*sequencePath, 30.0, mesh.vertexCount());
        if (frame < 0 || std::size_t(frame) >= seq.frames)
            throw Error(*sequencePath,
                        "has " + std::to_string(seq.frames) + " frames, no frame " + std::to_string(frame));
        positions.assign(seq.frame(frame), seq.frame(frame) + 3 * seq.vertices);
    }
    std::vector<float> colors;
    if (heatPath) colors = render::heatColors(readHeat(*heatPath, mesh.vertexCount()));
    render::Image image;
    if (useHead) {
        image = synth::renderHead(head, positions, width, height, yaw, heatPath ? &colors : nullptr);
    } else {
        render::RenderOptions options;
        options.width = width;
        options.height = height;
        options.view.yawDegrees = yaw;
        image = render::renderTriangles(positions, render::triangulate(mesh), colors, options);
    }
    render::writePng(out, image);
    std::cout << "wrote " << out << " (" << width << "x" << height << ")\n";
    return 0;
}

const cli::RegisterCommand reg{
    {"render", "draw a mesh, a sequence frame or the procedural head to a PNG", kUsage, run}};

}  // namespace
