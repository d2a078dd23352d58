#include "ViewportBenchmark.h"

#include <QElapsedTimer>
#include <QSize>
#include <QThread>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <numeric>

#include "parley/synth/ProceduralHead.h"
#include "viewport/LevelOfDetail.h"
#include "viewport/MeshGeometry.h"
#include "viewport/OffscreenRenderer.h"

namespace parley::gui {

namespace {

using widgets::OffscreenRenderer;
using widgets::RenderStyle;

constexpr int kRounds = 4;           // alternating old/new rounds per case
constexpr int kDistinctFrames = 24;  // the animation cycles through these

struct Timing {
    double seconds = 0, cpuSeconds = 0;
    int frames = 0;
    double fps() const { return frames / std::max(seconds, 1e-9); }
    double cpuMs() const { return 1e3 * cpuSeconds / std::max(frames, 1); }
};

// Playback uploads an animation's stored frames, so making them is not timed. A jaw-like wobble
// that changes every normal of the `share` of vertices furthest to the front (the face); the others
// stay exactly at rest, as a character's skull, hair and shoulders do.
std::vector<std::vector<float>> wobble(const parley::Mesh& mesh, double share) {
    std::vector<float> depth(mesh.vertexCount());
    for (std::size_t v = 0; v < depth.size(); ++v) depth[v] = mesh.positions[v * 3 + 2];
    std::vector<float> sorted = depth;
    const std::size_t moving = std::min(sorted.size(), std::size_t(share * double(sorted.size())));
    constexpr float kInf = std::numeric_limits<float>::infinity();
    float front = moving == 0 ? kInf : -kInf;  // vertices at least this far forward move
    if (moving > 0 && moving < sorted.size()) {
        std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() - moving), sorted.end());
        front = sorted[sorted.size() - moving];
    }
    std::vector<std::vector<float>> frames(kDistinctFrames, mesh.positions);
    for (int f = 0; f < kDistinctFrames; ++f)
        for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
            const float* rest = &mesh.positions[v * 3];
            if (depth[v] < front) continue;
            frames[f][v * 3 + 1] = rest[1] * (1.f + 0.02f * std::sin(0.3f * float(f + 1) + rest[0] * 40.f));
        }
    return frames;
}

// The ~100k-vertex case: the 85k head with its front-most triangles subdivided once more.
parley::Mesh denserFace(const parley::Mesh& mesh, std::size_t targetVertices) {
    const widgets::RenderTopology t = widgets::buildRenderTopology(mesh);
    const std::size_t faces = t.triangles.size() / 3;
    std::vector<float> depth(faces);
    for (std::size_t f = 0; f < faces; ++f)
        for (int k = 0; k < 3; ++k) depth[f] += mesh.positions[t.triangles[f * 3 + k] * 3 + 2];
    std::vector<std::size_t> order(faces);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return depth[a] > depth[b]; });
    // Each refined triangle adds about 1.5 vertices (its three midpoints, shared with neighbours).
    const std::size_t count = std::min(faces, (targetVertices - std::min(targetVertices, mesh.vertexCount())) * 2 / 3);
    std::vector<char> refine(faces, 0);
    for (std::size_t i = 0; i < count; ++i) refine[order[i]] = 1;
    return widgets::subdivideMidpoint(mesh, refine);
}

// With `lod`, each full frame is gathered to the LOD's vertices first, as the viewport does.
void run(OffscreenRenderer& renderer, const std::vector<std::vector<float>>& frames, int first, int count,
         const widgets::Camera& camera, QSize size, Timing* timing, const widgets::LevelOfDetail* lod = nullptr) {
    const RenderStyle style;
    std::vector<float> gathered(lod ? lod->vertexCount() * 3 : 0);
    renderer.finish();
    QElapsedTimer timer;
    timer.start();
    const std::clock_t cpu = std::clock();  // all of the process's threads: llvmpipe rasterises on its own
    for (int f = first; f < first + count; ++f) {
        const float* positions = frames[f % frames.size()].data();
        if (lod) {
            lod->gather(positions, 3, gathered.data());
            positions = gathered.data();
        }
        renderer.draw(positions, {}, camera, size, style);
        renderer.finish();  // a window's buffer swap waits for its frame: frames do not overlap
    }
    if (!timing) return;
    timing->seconds += double(timer.nsecsElapsed()) / 1e9;
    timing->cpuSeconds += double(std::clock() - cpu) / CLOCKS_PER_SEC;
    timing->frames += count;
}

// The current renderer and the legacy one, in alternating rounds (each starting first in turn).
void compare(const parley::Mesh& mesh, int samples, double movingShare, int frames, QSize size) {
    const auto poses = wobble(mesh, movingShare);
    OffscreenRenderer current(samples), legacy(samples);
    legacy.setLegacyPath(true);
    widgets::Camera camera;
    const widgets::Bounds b = widgets::boundsOf(mesh.positions.data(), mesh.vertexCount());
    camera.frame(b.center, b.radius);
    Timing timing[2];
    OffscreenRenderer* renderers[2] = {&current, &legacy};
    for (OffscreenRenderer* r : renderers) {
        r->setMesh(mesh);
        run(*r, poses, 0, 3, camera, size, nullptr);  // warm-up: shader compilation, first uploads
    }
    const int perRound = std::max(1, frames / kRounds);
    for (int round = 0; round < kRounds; ++round)
        for (int k = 0; k < 2; ++k) {
            const int which = (round + k) % 2;
            run(*renderers[which], poses, 3 + round * perRound, perRound, camera, size, &timing[which]);
        }
    const widgets::RenderTopology topology = widgets::buildRenderTopology(mesh);
    std::printf(
        "  %6zu vertices, %6zu triangles, %s, %3.0f%% moving: %6.1f fps, %5.1f ms CPU "
        "(old path %6.1f fps, %5.1f ms CPU): %.2fx fps, %.2fx CPU\n",
        mesh.vertexCount(), topology.triangles.size() / 3, samples ? "4x MSAA" : "no MSAA", 100 * movingShare,
        timing[0].fps(), timing[0].cpuMs(), timing[1].fps(), timing[1].cpuMs(),
        timing[0].fps() / std::max(timing[1].fps(), 1e-9), timing[1].cpuMs() / std::max(timing[0].cpuMs(), 1e-9));
    std::fflush(stdout);
}

// The full mesh against its level of detail (what the viewport draws while playing on a software
// renderer), in alternating rounds as above; the LOD's build is timed once.
void compareLevelOfDetail(const parley::Mesh& mesh, double movingShare, int frames, QSize size) {
    QElapsedTimer built;
    built.start();
    const widgets::LevelOfDetail lod = widgets::LevelOfDetail::build(mesh);
    const double buildSeconds = double(built.nsecsElapsed()) / 1e9;
    if (!lod.valid()) return;
    const auto poses = wobble(mesh, movingShare);
    OffscreenRenderer full(0), light(0);
    widgets::Camera camera;
    const widgets::Bounds b = widgets::boundsOf(mesh.positions.data(), mesh.vertexCount());
    camera.frame(b.center, b.radius);
    full.setMesh(mesh);
    light.setMesh(lod.mesh());
    run(full, poses, 0, 3, camera, size, nullptr);
    run(light, poses, 0, 3, camera, size, nullptr, &lod);
    Timing timing[2];
    const int perRound = std::max(1, frames / kRounds);
    for (int round = 0; round < kRounds; ++round)
        for (int k = 0; k < 2; ++k) {
            const int which = (round + k) % 2;
            run(which == 0 ? light : full, poses, 3 + round * perRound, perRound, camera, size, &timing[which],
                which == 0 ? &lod : nullptr);
        }
    std::printf(
        "  %6zu vertices, no MSAA, %3.0f%% moving, level of detail: %6zu vertices, %6zu triangles (built in %.2f s):"
        " %6.1f fps, %5.1f ms CPU (full mesh %6.1f fps, %5.1f ms CPU): %.2fx fps\n",
        mesh.vertexCount(), 100 * movingShare, lod.vertexCount(), lod.mesh().faceCount(), buildSeconds, timing[0].fps(),
        timing[0].cpuMs(), timing[1].fps(), timing[1].cpuMs(), timing[0].fps() / std::max(timing[1].fps(), 1e-9));
    std::fflush(stdout);
}

}  // namespace

int runViewportBenchmark(int frames) {
    const parley::Mesh head = parley::synth::buildHead().mesh;
    const parley::Mesh dense = widgets::subdivideMidpoint(head);
    const parley::Mesh denser = widgets::subdivideMidpoint(dense);
    const parley::Mesh character = denserFace(denser, 100000);
    const QSize size(1000, 700);  // the viewport in the 1600x1000 main window
    OffscreenRenderer probe(0);
    if (!probe.isValid()) {
        std::fprintf(stderr, "parley: --bench-viewport: %s\n", qPrintable(probe.error()));
        return 1;
    }
    std::printf(
        "viewport benchmark: %s, %dx%d, %d frames per case and path, %d CPU threads\n"
        "(new positions every frame, as during playback; old path = the renderer before issue 17: one shader\n"
        " for all modes, every normal recomputed and both vertex buffers uploaded in full every frame)\n",
        qPrintable(probe.rendererName()), size.width(), size.height(), frames, QThread::idealThreadCount());
    for (const parley::Mesh* mesh : {&head, &dense})
        for (int samples : {4, 0}) compare(*mesh, samples, 1.0, frames, size);
    // The app turns multisampling off on software renderers; big meshes are timed without it.
    for (const parley::Mesh* mesh : {&denser, &character})
        for (double share : {1.0, 0.3}) compare(*mesh, 0, share, frames, size);
    // What the viewport draws of them while playing on a software renderer.
    for (const parley::Mesh* mesh : {&denser, &character})
        for (double share : {1.0, 0.3}) compareLevelOfDetail(*mesh, share, frames, size);
    return 0;
}

}  // namespace parley::gui
