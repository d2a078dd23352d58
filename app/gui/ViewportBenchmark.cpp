#include "ViewportBenchmark.h"

#include <QElapsedTimer>
#include <QSize>
#include <QThread>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "parley/synth/ProceduralHead.h"
#include "viewport/MeshGeometry.h"
#include "viewport/OffscreenRenderer.h"

namespace parley::gui {

namespace {

using widgets::OffscreenRenderer;
using widgets::RenderStyle;

double framesPerSecond(OffscreenRenderer& renderer, const parley::Mesh& mesh, int frames, QSize size, bool cull) {
    renderer.setMesh(mesh);
    widgets::Camera camera;
    const widgets::Bounds b = widgets::boundsOf(mesh.positions.data(), mesh.vertexCount());
    camera.frame(b.center, b.radius);
    RenderStyle style;
    style.cullHidden = cull;
    std::vector<float> p = mesh.positions;
    QElapsedTimer timer;
    for (int f = -3; f < frames; ++f) {  // three warm-up frames
        if (f == 0) {
            renderer.finish();
            timer.start();
        }
        // A jaw-like wobble so every vertex moves and the normals change every frame.
        for (std::size_t v = 0; v < mesh.vertexCount(); ++v)
            p[v * 3 + 1] = mesh.positions[v * 3 + 1] * (1.f + 0.02f * std::sin(0.3f * float(f) + mesh.positions[v * 3] * 40.f));
        renderer.draw(p.data(), {}, camera, size, style);
    }
    renderer.finish();
    return frames / (double(timer.nsecsElapsed()) / 1e9);
}

}  // namespace

int runViewportBenchmark(int frames) {
    const parley::Mesh head = parley::synth::buildHead().mesh;
    const parley::Mesh dense = widgets::subdivideMidpoint(head);
    const QSize size(1000, 700);  // the viewport in the 1600x1000 main window
    OffscreenRenderer probe(0);
    if (!probe.isValid()) {
        std::fprintf(stderr, "parley: --bench-viewport: %s\n", qPrintable(probe.error()));
        return 1;
    }
    std::printf("viewport benchmark: %s, %dx%d, %d frames per case, %d CPU threads\n"
                "(new positions and normals uploaded every frame, as during playback)\n",
                qPrintable(probe.rendererName()), size.width(), size.height(), frames, QThread::idealThreadCount());
    for (const parley::Mesh* mesh : {&head, &dense}) {
        const auto topology = widgets::buildRenderTopology(*mesh);
        for (int samples : {4, 0}) {
            OffscreenRenderer renderer(samples);
            const double culled = framesPerSecond(renderer, *mesh, frames, size, true);
            const double baseline = framesPerSecond(renderer, *mesh, frames, size, false);
            std::printf("  %6zu vertices, %6zu triangles, %s: %6.1f fps (without culling %6.1f fps: %.2fx)%s\n",
                        mesh->vertexCount(), topology.triangles.size() / 3, samples ? "4x MSAA" : "no MSAA", culled,
                        baseline, culled / std::max(baseline, 1e-9),
                        topology.cull == widgets::RenderTopology::Cull::None ? " [open mesh: no culling]" : "");
            std::fflush(stdout);
        }
    }
    return 0;
}

}  // namespace parley::gui
