// Measures (does not assert) how many frames per second the renderer sustains with a fresh
// vertex upload and normal recomputation every frame, for a 5k- and a ~20k-vertex head, at
// 1000x700 (the viewport in the main window), with and without 4x MSAA. On Mesa llvmpipe this is the software-rendering figure the GUI gets.
#include <QElapsedTimer>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

#include "GlFixtures.h"
#include "parley/synth/ProceduralHead.h"
#include "viewport/OffscreenRenderer.h"

using namespace parley::widgets;

namespace {
double measureFps(const parley::Mesh& mesh, int frames, QSize size, int samples) {
    OffscreenRenderer r(samples);
    if (!r.isValid()) return 0;
    r.setMesh(mesh);
    Camera cam;
    const Bounds b = boundsOf(mesh.positions.data(), mesh.vertexCount());
    cam.frame(b.center, b.radius);
    std::vector<float> p = mesh.positions;
    QElapsedTimer t;
    QImage last;
    for (int f = -3; f < frames; ++f) {   // three warm-up frames
        if (f == 0) t.start();
        for (std::size_t v = 0; v < mesh.vertexCount(); ++v)   // a jaw-like wobble: every vertex moves
            p[v * 3 + 1] = mesh.positions[v * 3 + 1] * (1.f + 0.02f * std::sin(0.3f * float(f) + mesh.positions[v * 3] * 40.f));
        r.draw(p.data(), {}, cam, size, {});
    }
    r.finish();
    last = r.render(nullptr, {}, cam, size, {});
    EXPECT_FALSE(last.isNull());
    return frames / (t.nsecsElapsed() / 1e9);
}
}  // namespace

TEST(ViewportThroughput, ProceduralHeadAndSubdivided) {
    PARLEY_REQUIRE_DISPLAY();
    const parley::Mesh head = parley::synth::buildHead().mesh;
    const parley::Mesh dense = subdivideMidpoint(head);
    // The viewport's usual size in the 1600x1000 main window, with and without 4x MSAA.
    const QSize size(1000, 700);
    const double fpsHead = measureFps(head, 20, size, 4), fpsDense = measureFps(dense, 10, size, 4);
    const double fpsHead1 = measureFps(head, 20, size, 0), fpsDense1 = measureFps(dense, 10, size, 0);
    std::printf("[throughput] per frame: new positions, normals, upload, draw; 1000x700\n"
                "[throughput] %zu vertices: %.1f fps (4x MSAA), %.1f fps (no MSAA)\n"
                "[throughput] %zu vertices: %.1f fps (4x MSAA), %.1f fps (no MSAA)\n",
                head.vertexCount(), fpsHead, fpsHead1, dense.vertexCount(), fpsDense, fpsDense1);
    RecordProperty("fps_head_msaa", std::to_string(fpsHead));
    RecordProperty("fps_dense_msaa", std::to_string(fpsDense));
    RecordProperty("fps_head", std::to_string(fpsHead1));
    RecordProperty("fps_dense", std::to_string(fpsDense1));
    EXPECT_GT(fpsHead, 0.0);
    EXPECT_GT(fpsDense, 0.0);
}
