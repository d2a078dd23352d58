#include "viewport/OffscreenRenderer.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLVersionFunctionsFactory>
#include <QSurfaceFormat>

namespace parley::widgets {

OffscreenRenderer::OffscreenRenderer(int samples) : samples_(samples) {
    QSurfaceFormat format = QSurfaceFormat::defaultFormat();
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    context_ = std::make_unique<QOpenGLContext>();
    context_->setFormat(format);
    if (QOpenGLContext* shared = QOpenGLContext::globalShareContext()) context_->setShareContext(shared);
    if (!context_->create()) {
        error_ = QStringLiteral("cannot create an OpenGL 3.3 core context");
        return;
    }
    surface_ = std::make_unique<QOffscreenSurface>();
    surface_->setFormat(context_->format());
    surface_->create();
    if (!makeCurrent()) {
        error_ = QStringLiteral("cannot make the offscreen OpenGL context current");
        return;
    }
    gl_ = QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_3_3_Core>(context_.get());
    if (!gl_) {
        error_ = QStringLiteral("OpenGL 3.3 core functions are not available (got %1.%2)")
                     .arg(context_->format().majorVersion())
                     .arg(context_->format().minorVersion());
        return;
    }
    renderer_ = std::make_unique<MeshRenderer>(gl_);
}

OffscreenRenderer::~OffscreenRenderer() {
    if (context_ && makeCurrent()) {
        renderer_.reset();
        fbo_.reset();
        context_->doneCurrent();
    }
}

bool OffscreenRenderer::makeCurrent() { return context_ && surface_ && context_->makeCurrent(surface_.get()); }

void OffscreenRenderer::setMesh(const parley::Mesh& mesh) {
    if (!isValid() || !makeCurrent()) return;
    mesh_ = mesh;
    renderer_->setTopology(buildRenderTopology(mesh_));
    renderer_->setPositions(mesh_.positions.data());
}

void OffscreenRenderer::setLegacyPath(bool legacy) {
    if (isValid() && makeCurrent()) renderer_->setLegacyPath(legacy);
}

QImage OffscreenRenderer::render(const float* positions, const std::vector<float>& scalars, const Camera& camera,
                                 QSize size, const RenderStyle& style, bool background) {
    draw(positions, scalars, camera, size, style, background);
    if (!fbo_) return {};
    return fbo_->toImage(true).convertToFormat(QImage::Format_RGB32);
}

void OffscreenRenderer::draw(const float* positions, const std::vector<float>& scalars, const Camera& camera,
                             QSize size, const RenderStyle& style, bool background) {
    if (!isValid() || !makeCurrent()) return;
    if (!fbo_ || fbo_->size() != size) {
        QOpenGLFramebufferObjectFormat f;
        f.setAttachment(QOpenGLFramebufferObject::Depth);
        f.setSamples(samples_);
        fbo_ = std::make_unique<QOpenGLFramebufferObject>(size, f);
    }
    fbo_->bind();
    gl_->glViewport(0, 0, size.width(), size.height());
    gl_->glClearColor(0.09f, 0.09f, 0.11f, 1.f);
    gl_->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (background) renderer_->drawBackground(QColor(58, 62, 70), QColor(24, 25, 29));
    if (positions) renderer_->setPositions(positions);
    if (style.shading != RenderStyle::Shading::Lit) renderer_->setScalars(scalars);
    renderer_->draw(camera.view(), camera.projection(float(size.width()) / float(std::max(1, size.height()))), style);
    fbo_->release();
}

QString OffscreenRenderer::rendererName() {
    if (!gl_ || !makeCurrent()) return {};
    return QString::fromLatin1(reinterpret_cast<const char*>(gl_->glGetString(GL_RENDERER)));
}

void OffscreenRenderer::finish() {
    if (gl_ && makeCurrent()) gl_->glFinish();
}

}  // namespace parley::widgets
