#pragma once
// A tiny dataset in the FaceFormer layout, written by the tests: an 8x8 grid "face" whose lower
// rows open with the loudness of tone-burst "speech" and whose upper rows move in a
// speaker-specific rhythm (a style that the audio cannot explain).
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <unistd.h>

#include "parley/base/Audio.h"
#include "parley/base/Mesh.h"
#include "parley/base/MeshIO.h"
#include "parley/base/Npy.h"
#include "parley/base/RegionMask.h"
#include "parley/base/VertexSequence.h"

namespace parley::test {

inline Mesh gridMesh(int side = 8, float offset = 0.f) {
    Mesh m;
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
            m.positions.push_back(float(x) / (side - 1) + offset);
            m.positions.push_back(float(y) / (side - 1));
            m.positions.push_back(0.1f * std::sin(float(x)) + offset);
        }
    for (int y = 0; y + 1 < side; ++y)
        for (int x = 0; x + 1 < side; ++x) {
            const auto i = std::uint32_t(y * side + x);
            m.addFace({i, i + 1, i + std::uint32_t(side) + 1, i + std::uint32_t(side)});
        }
    return m;
}

struct TinyClip {
    std::vector<float> audio;  // 16 kHz
    VertexSequence motion;
};

// Loudness envelope of random syllables; the lower rows follow it, the upper rows follow the
// speaker's own rhythm `styleRate` with amplitude `styleAmp`.
inline TinyClip makeClip(const Mesh& templ, int side, double seconds, unsigned seed, double styleAmp,
                         double styleRate) {
    std::mt19937 rng(seed);
    const int sr = 16000;
    const std::size_t samples = std::size_t(seconds * sr);
    std::vector<float> env(samples, 0.f);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (double t = 0.05; t < seconds - 0.2; t += 0.15 + 0.2 * u(rng)) {
        const double len = 0.08 + 0.1 * u(rng), amp = 0.3 + 0.7 * u(rng);
        for (std::size_t i = std::size_t(t * sr); i < std::min(samples, std::size_t((t + len) * sr)); ++i)
            env[i] = float(amp * std::sin(M_PI * (double(i) / sr - t) / len));
    }
    TinyClip c;
    c.audio.resize(samples);
    const double f0 = 180 + 80 * u(rng);
    for (std::size_t i = 0; i < samples; ++i) c.audio[i] = float(0.5 * env[i] * std::sin(2 * M_PI * f0 * i / sr));
    const double fps = 30.0;
    const auto frames = std::size_t(std::lround(seconds * fps));
    c.motion = VertexSequence(frames, templ.vertexCount(), fps);
    const double phase = u(rng) * 6.28;
    for (std::size_t f = 0; f < frames; ++f) {
        const double open = env[std::min(samples - 1, std::size_t(f / fps * sr))];
        const double brow = styleAmp * std::sin(2 * M_PI * styleRate * f / fps + phase);
        float* p = c.motion.frame(f);
        for (int y = 0; y < side; ++y)
            for (int x = 0; x < side; ++x) {
                const std::size_t v = std::size_t(y * side + x);
                double dy = 0;
                if (y < side / 3) dy = -0.15 * open * (side / 3 - y);
                if (y >= side - 2) dy = brow;
                for (int a = 0; a < 3; ++a) p[v * 3 + a] = templ.positions[v * 3 + a];
                p[v * 3 + 1] += float(dy);
            }
    }
    return c;
}

// speakers x clips per speaker, clip lengths varying around `seconds`.
inline std::string writeTinyCorpus(const std::string& root, int speakers = 3, int clips = 10, double seconds = 2.0,
                                   int side = 8) {
    namespace fs = std::filesystem;
    fs::remove_all(root);
    fs::create_directories(fs::path(root) / "wav");
    fs::create_directories(fs::path(root) / "vertices_npy");
    fs::create_directories(fs::path(root) / "templates");
    fs::create_directories(fs::path(root) / "masks");
    VertexIndices lips, upper;
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
            if (y < side / 3) lips.push_back(std::uint32_t(y * side + x));
            if (y >= side - 2) upper.push_back(std::uint32_t(y * side + x));
        }
    writeIndexList((fs::path(root) / "masks" / "lips.txt").string(), lips);
    writeIndexList((fs::path(root) / "masks" / "upper.txt").string(), upper);
    for (int s = 0; s < speakers; ++s) {
        const std::string subject = "S" + std::to_string(s + 1);
        const Mesh templ = gridMesh(side, 0.02f * s);
        writeMesh((fs::path(root) / "templates" / (subject + ".obj")).string(), templ);
        for (int k = 0; k < clips; ++k) {
            char name[32];
            std::snprintf(name, sizeof name, "sentence%02d", k + 1);
            const std::string base = subject + "_" + name;
            const double len = seconds * (0.8 + 0.4 * ((k * 7 + s * 3) % 10) / 10.0);
            const TinyClip c = makeClip(templ, side, len, unsigned(100 * s + k), 0.02 * (s + 1), 0.5 + 0.5 * s);
            writeWav((fs::path(root) / "wav" / (base + ".wav")).string(), c.audio, 16000);
            writeSequenceNpy((fs::path(root) / "vertices_npy" / (base + ".npy")).string(), c.motion);
        }
    }
    return root;
}

inline std::string tempDir(const std::string& name) {
    // Per process: ctest runs each test as its own process, two at a time.
    auto p = std::filesystem::path(PARLEY_BINARY_DIR) / "test-tmp" / ("model-" + std::to_string(::getpid())) / name;
    std::filesystem::create_directories(p);
    return p.string();
}

}  // namespace parley::test
