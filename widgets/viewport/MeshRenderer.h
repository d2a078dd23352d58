#pragma once
// Draws one deforming mesh with OpenGL 3.3 core: each frame the vertices that moved and their
// one-ring get new normals and only their ranges of the position and normal buffers are uploaded
// (same topology, new positions); indices are uploaded once. Shading modes: lit skin, heat map of
// a per-vertex scalar, and highlight (a painted region), each its own program (SurfaceShaders).
// The wireframe is the polygon edges drawn over the surface. All calls need the owner's context current.
#include <QColor>
#include <QOpenGLShaderProgram>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "viewport/DeformingSurface.h"
#include "viewport/MeshGeometry.h"
#include "viewport/SurfaceShaders.h"

class QOpenGLFunctions_3_3_Core;

namespace parley::widgets {

struct RenderStyle {
    enum class Shading { Lit, Heat, Highlight };
    Shading shading = Shading::Lit;
    bool wireframe = false;
    float scalarMax = 1.f;  // scalar mapped to the top of the ramp
    QColor base{206, 176, 160};
    QColor highlight{90, 170, 255};
    bool vertexColors = true;  // use per-vertex colours when the mesh has them (lit shading)
    bool cullHidden = true;    // skip back faces where the topology proves them hidden (RenderTopology::cull)
};

class MeshRenderer {
public:
    explicit MeshRenderer(QOpenGLFunctions_3_3_Core* gl);
    ~MeshRenderer();
    MeshRenderer(const MeshRenderer&) = delete;
    MeshRenderer& operator=(const MeshRenderer&) = delete;

    // The renderer before issue 17 (one run-time-switched shader, all normals recomputed and both
    // buffers uploaded in full every frame): only the viewport benchmark's baseline uses it.
    void setLegacyPath(bool legacy);

    void setTopology(const RenderTopology& topology);
    void setPositions(const float* positions);           // 3N floats; normals are updated here
    void setScalars(const std::vector<float>& scalars);  // N floats (empty = zeros)
    void setColors(const std::vector<float>& colors);    // 3N sRGB floats (empty = none)
    bool hasGeometry() const { return vertexCount_ > 0 && triangleIndexCount_ > 0; }
    std::size_t vertexCount() const { return vertexCount_; }
    const std::vector<float>& positions() const { return surface_.positions(); }
    const std::vector<float>& normals() const { return surface_.normals(); }

    void draw(const glm::mat4& view, const glm::mat4& projection, const RenderStyle& style);
    // A vertical gradient behind everything; call first with depth writes off.
    void drawBackground(const QColor& top, const QColor& bottom);

private:
    QOpenGLShaderProgram& program(shaders::Surface variant);
    void setCamera(QOpenGLShaderProgram& program, const glm::mat4& view, const glm::mat4& projection);

    QOpenGLFunctions_3_3_Core* gl_;
    std::unique_ptr<QOpenGLShaderProgram> programs_[shaders::kSurfaceVariants], legacy_, background_;
    bool useLegacy_ = false;
    unsigned vao_ = 0, emptyVao_ = 0, positionVbo_ = 0, normalVbo_ = 0, scalarVbo_ = 0, triangleEbo_ = 0, edgeEbo_ = 0;
    unsigned rampTexture_ = 0, colorVbo_ = 0;
    bool hasColors_ = false;
    RenderTopology::Cull cull_ = RenderTopology::Cull::None;
    std::size_t vertexCount_ = 0, triangleIndexCount_ = 0, edgeIndexCount_ = 0;
    DeformingSurface surface_;
};

}  // namespace parley::widgets
