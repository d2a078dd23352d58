// The renderer of issue 17 against the one before it: each shading mode's own program draws what
// the single run-time-switched program drew, and frames uploaded in part (only the vertices that
// moved and their one-ring) draw exactly what a full upload of the same frame draws.
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLVersionFunctionsFactory>
#include <gtest/gtest.h>

#include "GlFixtures.h"
#include "viewport/OffscreenRenderer.h"

using namespace parley::widgets;
using namespace parley::widgets::testing;

namespace {

constexpr int kSize = 160;

// A MeshRenderer of its own (OffscreenRenderer has no vertex colours), legacy or current.
class Harness {
public:
    explicit Harness(bool legacy) {
        context_.setFormat(QSurfaceFormat::defaultFormat());
        if (!context_.create()) return;
        surface_.setFormat(context_.format());
        surface_.create();
        if (!context_.makeCurrent(&surface_)) return;
        gl_ = QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_3_3_Core>(&context_);
        if (!gl_) return;
        QOpenGLFramebufferObjectFormat f;
        f.setAttachment(QOpenGLFramebufferObject::Depth);
        fbo_ = std::make_unique<QOpenGLFramebufferObject>(QSize(kSize, kSize), f);
        renderer_ = std::make_unique<MeshRenderer>(gl_);
        renderer_->setLegacyPath(legacy);
    }
    ~Harness() {
        if (context_.makeCurrent(&surface_)) {
            renderer_.reset();
            fbo_.reset();
        }
    }
    bool valid() const { return renderer_ != nullptr; }
    MeshRenderer& renderer() {
        context_.makeCurrent(&surface_);
        return *renderer_;
    }
    QImage render(const Camera& camera, const RenderStyle& style) {
        context_.makeCurrent(&surface_);
        fbo_->bind();
        gl_->glViewport(0, 0, kSize, kSize);
        gl_->glClearColor(0.1f, 0.1f, 0.12f, 1.f);
        gl_->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        renderer_->draw(camera.view(), camera.projection(1.f), style);
        fbo_->release();
        return fbo_->toImage(true).convertToFormat(QImage::Format_RGB32);
    }

private:
    QOpenGLContext context_;
    QOffscreenSurface surface_;
    QOpenGLFunctions_3_3_Core* gl_ = nullptr;
    std::unique_ptr<QOpenGLFramebufferObject> fbo_;
    std::unique_ptr<MeshRenderer> renderer_;
};

int maxChannelDifference(const QImage& a, const QImage& b) {
    if (a.size() != b.size()) return 255;
    int worst = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            worst = std::max(
                {worst, std::abs(qRed(p) - qRed(q)), std::abs(qGreen(p) - qGreen(q)), std::abs(qBlue(p) - qBlue(q))});
        }
    return worst;
}

Camera cameraFor(const parley::Mesh& m) {
    Camera cam;
    const Bounds b = boundsOf(m.positions.data(), m.vertexCount());
    cam.frame(b.center, b.radius);
    cam.setOrientation(0.5f, 0.3f);
    return cam;
}

}  // namespace

TEST(RenderPath, EachModesProgramDrawsWhatTheLegacyProgramDrew) {
    PARLEY_REQUIRE_DISPLAY();
    Harness current(false), legacy(true);
    ASSERT_TRUE(current.valid() && legacy.valid());
    const parley::Mesh mesh = bumpySphere(24, 32);
    const RenderTopology topo = buildRenderTopology(mesh);
    std::vector<float> height(mesh.vertexCount()), colors(mesh.vertexCount() * 3);
    for (std::size_t v = 0; v < height.size(); ++v) {
        height[v] = mesh.positions[v * 3 + 1] + 0.11f;
        for (int k = 0; k < 3; ++k) colors[v * 3 + k] = 0.3f + 0.6f * std::abs(std::sin(float(v) * 0.37f + float(k)));
    }
    const Camera cam = cameraFor(mesh);
    for (Harness* h : {&current, &legacy}) {
        h->renderer().setTopology(topo);
        h->renderer().setPositions(mesh.positions.data());
        h->renderer().setScalars(height);
    }
    struct Case {
        const char* name;
        RenderStyle::Shading shading;
        bool wireframe, colors;
    };
    for (const Case& c : {Case{"lit", RenderStyle::Shading::Lit, false, false},
                          Case{"lit, vertex colours", RenderStyle::Shading::Lit, false, true},
                          Case{"heat", RenderStyle::Shading::Heat, false, false},
                          Case{"highlight", RenderStyle::Shading::Highlight, false, false},
                          Case{"lit wireframe", RenderStyle::Shading::Lit, true, true},
                          Case{"heat wireframe", RenderStyle::Shading::Heat, true, false}}) {
        SCOPED_TRACE(c.name);
        RenderStyle style;
        style.shading = c.shading;
        style.wireframe = c.wireframe;
        style.scalarMax = 0.22f;
        for (Harness* h : {&current, &legacy}) h->renderer().setColors(c.colors ? colors : std::vector<float>{});
        const QImage a = current.render(cam, style), b = legacy.render(cam, style);
        // The same formulas; llvmpipe may round a last bit differently in a differently compiled shader.
        EXPECT_LE(maxChannelDifference(a, b), 1);
        EXPECT_GT(compareImages(a, QImage(a.size(), QImage::Format_RGB32)).meanAbs, 5.0);  // it drew something
    }
}

TEST(RenderPath, PartialUploadsDrawTheFullFrame) {
    PARLEY_REQUIRE_DISPLAY();
    const parley::Mesh mesh = bumpySphere(40, 48);
    const Camera cam = cameraFor(mesh);
    // Frames that move both polar caps of the sphere (far apart in the vertex order, so two
    // uploads; together under a third of the vertices) by different amounts.
    std::vector<std::vector<float>> frames;
    for (float amount : {0.01f, 0.025f, -0.005f}) {
        std::vector<float> p = mesh.positions;
        for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
            const float y = std::abs(p[v * 3 + 1]);
            if (y > 0.09f) p[v * 3 + 2] += amount * (y - 0.09f) * 100.f;
        }
        frames.push_back(p);
    }
    OffscreenRenderer streamed;
    ASSERT_TRUE(streamed.isValid()) << streamed.error().toStdString();
    streamed.setMesh(mesh);
    for (std::size_t f = 0; f < frames.size(); ++f) {
        SCOPED_TRACE(f);
        const QImage partial = streamed.render(frames[f].data(), {}, cam, {kSize, kSize}, {});
        parley::Mesh posed = mesh;  // a renderer that starts from this frame uploads all of it
        posed.positions = frames[f];
        OffscreenRenderer fresh;
        fresh.setMesh(posed);
        const QImage full = fresh.render(nullptr, {}, cam, {kSize, kSize}, {});
        EXPECT_EQ(maxChannelDifference(partial, full), 0);
    }
}
