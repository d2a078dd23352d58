#pragma once
// Renders meshes to images without a window: the W inspector's thumbnails, library thumbnails,
// the GL regression test and the viewport benchmark. Owns its context, surface and a
// multisampled framebuffer; must be used from the GUI thread.
#include <QImage>
#include <QSize>
#include <memory>

#include "parley/base/Mesh.h"
#include "viewport/Camera.h"
#include "viewport/MeshRenderer.h"

class QOpenGLContext;
class QOffscreenSurface;
class QOpenGLFramebufferObject;
class QOpenGLFunctions_3_3_Core;

namespace parley::widgets {

class OffscreenRenderer {
public:
    explicit OffscreenRenderer(int samples = 4);  // multisampling of the framebuffer
    ~OffscreenRenderer();
    bool isValid() const { return renderer_ != nullptr; }
    QString error() const { return error_; }
    QString rendererName();  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

    void setMesh(const parley::Mesh& mesh);
    void setLegacyPath(bool legacy);  // MeshRenderer::setLegacyPath (the viewport benchmark's baseline)
    // One frame. `positions` null = the mesh's rest pose; scalars only used by heat shading.
    QImage render(const float* positions, const std::vector<float>& scalars, const Camera& camera, QSize size,
                  const RenderStyle& style, bool background = true);
    // The same without reading the image back (benchmarks measure what a window would pay).
    void draw(const float* positions, const std::vector<float>& scalars, const Camera& camera, QSize size,
              const RenderStyle& style, bool background = true);
    void finish();  // waits for the GPU (benchmarks)

private:
    bool makeCurrent();
    std::unique_ptr<QOpenGLContext> context_;
    std::unique_ptr<QOffscreenSurface> surface_;
    std::unique_ptr<QOpenGLFramebufferObject> fbo_;
    QOpenGLFunctions_3_3_Core* gl_ = nullptr;
    std::unique_ptr<MeshRenderer> renderer_;
    parley::Mesh mesh_;
    QString error_;
    int samples_ = 4;
};

}  // namespace parley::widgets
