// parley-cli demo: the main job on the embedded default, end to end and headless. espeak-ng
// speaks a line, the bundled default model animates the procedural head from that audio alone,
// and the result is exported the ways users take it elsewhere (PC2 for Blender's Mesh Cache
// modifier, an OBJ sequence, NPY) with a contact sheet of frames to look at.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "CommandRegistry.h"
#include "ResourcePaths.h"
#include "parley/base/Audio.h"
#include "parley/base/Error.h"
#include "parley/base/SequenceIO.h"
#include "parley/model/Animator.h"
#include "parley/render/Png.h"
#include "parley/render/SoftwareRenderer.h"
#include "parley/synth/Espeak.h"

namespace {

namespace fs = std::filesystem;

// The frames where the mouth moves most, spread over the clip, so the sheet shows speech shapes
// rather than pauses: per frame, the largest displacement from the template.
std::vector<std::size_t> pickFrames(const parley::VertexSequence& s, const parley::Mesh& templ, std::size_t count) {
    std::vector<std::size_t> picks;
    if (s.frames == 0) return picks;
    const std::size_t segments = std::min(count, s.frames);
    for (std::size_t k = 0; k < segments; ++k) {
        const std::size_t begin = k * s.frames / segments, end = (k + 1) * s.frames / segments;
        std::size_t best = begin;
        float bestMotion = -1.f;
        for (std::size_t t = begin; t < end; ++t) {
            const float* f = s.frame(t);
            float motion = 0.f;
            for (std::size_t i = 0; i < s.vertices * 3; ++i)
                motion = std::max(motion, std::abs(f[i] - templ.positions[i]));
            if (motion > bestMotion) bestMotion = motion, best = t;
        }
        picks.push_back(best);
    }
    return picks;
}

parley::render::Image contactSheet(const parley::VertexSequence& s, const parley::Mesh& templ,
                                   const std::vector<std::size_t>& frames) {
    parley::render::RenderOptions options;
    options.width = 240;
    options.height = 280;
    // One framing for every tile (the template's bounding box), so the tiles line up.
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
    for (std::size_t i = 0; i < templ.vertexCount(); ++i)
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], templ.positions[3 * i + a]);
            hi[a] = std::max(hi[a], templ.positions[3 * i + a]);
        }
    options.view.center = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
    options.view.radius = 0.5 * std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    const auto triangles = parley::render::triangulate(templ);
    parley::render::Image sheet(options.width * int(frames.size()), options.height, options.background);
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const float* f = s.frame(frames[k]);
        const std::vector<float> positions(f, f + s.vertices * 3);
        sheet.paste(parley::render::renderTriangles(positions, triangles, {}, options), int(k) * options.width, 0);
    }
    return sheet;
}

int runDemo(parley::cli::Arguments& args) {
    const fs::path out = args.option("out", "parley-demo");
    const std::string text =
        args.option("text", "Parley turns speech into a moving face. Bring your own voice, or borrow mine.");
    const std::string language = args.option("language", "en");
    const std::string modelPath = args.option("model", "");
    args.finish();

    fs::create_directories(out);
    const std::string checkpoint = modelPath.empty() ? parley::cli::defaultModelPath() : modelPath;
    parley::model::Animator animator(checkpoint);
    const parley::Mesh& head = animator.defaultTemplate();
    std::cout << "model      " << checkpoint << " (" << animator.info().preset << ", " << animator.info().audioEncoder
              << " audio encoder, " << animator.info().vertexCount << " vertices)\n";

    parley::synth::VoiceSettings voice;
    voice.language = language;
    const auto utterance = parley::synth::EspeakEngine::instance().speak(text, voice);
    const std::string wavPath = (out / "speech.wav").string();
    parley::writeWav(wavPath, utterance.samples, utterance.sampleRate);
    const parley::AudioClip audio = parley::loadAudio(wavPath);
    std::cout << "speech     " << wavPath << " (" << audio.duration() << " s, espeak-ng voice '" << voice.espeakName()
              << "')\n";

    const auto animation = animator.animate(audio, animator.neutralStyle(), head);
    const std::string pc2 = (out / "face.pc2").string(), npy = (out / "face.npy").string();
    const std::string objs = (out / "obj").string();
    parley::writeSequence(pc2, animation, &head);
    parley::writeSequence(npy, animation, &head);
    parley::writeObjSequence(objs, "face", animation, head);
    std::cout << "animation  " << animation.frames << " frames at " << animation.fps << " fps -> " << pc2 << ", " << npy
              << ", " << objs << "/face_####.obj\n";

    const std::string sheetPath = (out / "frames.png").string();
    parley::render::writePng(sheetPath, contactSheet(animation, head, pickFrames(animation, head, 6)));
    std::cout << "frames     " << sheetPath << "\n\n"
              << "In Blender: import " << objs << "/face_0001.obj, add a Mesh Cache modifier, pick " << pc2
              << "\n(format PC2), and play it with " << wavPath << " as a sound strip.\n";
    return 0;
}

const parley::cli::RegisterCommand reg{
    {"demo", "speak a line and animate the built-in head with the default model",
     "usage: parley-cli demo [--out DIR] [--text TEXT] [--language LANG] [--model CKPT]\n"
     "\n"
     "Parley's main job on its embedded default, with nothing to bring: espeak-ng speaks TEXT,\n"
     "the bundled default model animates the procedural head from the audio alone (neutral style),\n"
     "and the animation is written as DIR/face.pc2, DIR/face.npy and DIR/obj/face_####.obj, with\n"
     "the speech as DIR/speech.wav and a contact sheet of frames as DIR/frames.png.\n"
     "\n"
     "options:\n"
     "  --out DIR          output folder (default: parley-demo)\n"
     "  --text TEXT        what to say (default: a line about Parley)\n"
     "  --language LANG    espeak-ng language, e.g. en, de, fr, es (default: en)\n"
     "  --model CKPT       another checkpoint instead of the bundled default\n",
     runDemo}};

}  // namespace
