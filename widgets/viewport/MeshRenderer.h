#pragma once
// Draws one deforming mesh with OpenGL 3.3 core: positions and normals are streamed into their
// vertex buffers every frame (same topology, new positions), indices are uploaded once. Shading
// modes: lit skin, heat map of a per-vertex scalar, and highlight (a painted region). The
// wireframe is the polygon edges drawn over the surface. All calls need the owner's context current.
#include <QColor>
#include <QOpenGLShaderProgram>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "viewport/MeshGeometry.h"

class QOpenGLFunctions_3_3_Core;

namespace parley::widgets {

struct RenderStyle {
    enum class Shading { Lit, Heat, Highlight };
    Shading shading = Shading::Lit;
    bool wireframe = false;
    float scalarMax = 1.f;     // scalar mapped to the top of the ramp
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

    void setTopology(const RenderTopology& topology);
    void setPositions(const float* positions);   // 3N floats; normals are recomputed here
    void setScalars(const std::vector<float>& scalars);   // N floats (empty = zeros)
    void setColors(const std::vector<float>& colors);     // 3N sRGB floats (empty = none)
    bool hasGeometry() const { return vertexCount_ > 0 && triangleIndexCount_ > 0; }
    std::size_t vertexCount() const { return vertexCount_; }
    const std::vector<float>& positions() const { return positions_; }
    const std::vector<float>& normals() const { return normals_; }

    void draw(const glm::mat4& view, const glm::mat4& projection, const RenderStyle& style);
    // A vertical gradient behind everything; call first with depth writes off.
    void drawBackground(const QColor& top, const QColor& bottom);

private:
    QOpenGLFunctions_3_3_Core* gl_;
    std::unique_ptr<QOpenGLShaderProgram> surface_, background_;
    unsigned vao_ = 0, emptyVao_ = 0, positionVbo_ = 0, normalVbo_ = 0, scalarVbo_ = 0, triangleEbo_ = 0, edgeEbo_ = 0;
    unsigned rampTexture_ = 0, colorVbo_ = 0;
    bool hasColors_ = false;
    RenderTopology::Cull cull_ = RenderTopology::Cull::None;
    std::size_t vertexCount_ = 0, triangleIndexCount_ = 0, edgeIndexCount_ = 0;
    std::vector<std::uint32_t> triangles_;
    std::vector<float> positions_, normals_;
};

}  // namespace parley::widgets
