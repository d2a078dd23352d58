#include "viewport/MeshRenderer.h"

#include <QOpenGLFunctions_3_3_Core>
#include <glm/gtc/type_ptr.hpp>

#include "viewport/Colormap.h"

namespace parley::widgets {
namespace {

glm::vec3 rgb(const QColor& c) { return {float(c.redF()), float(c.greenF()), float(c.blueF())}; }

std::unique_ptr<QOpenGLShaderProgram> buildProgram(const QByteArray& vs, const QByteArray& fs) {
    auto p = std::make_unique<QOpenGLShaderProgram>();
    if (!p->addShaderFromSourceCode(QOpenGLShader::Vertex, vs) ||
        !p->addShaderFromSourceCode(QOpenGLShader::Fragment, fs) || !p->link())
        qWarning("Parley viewport: shader build failed: %s", qPrintable(p->log()));
    return p;
}

}  // namespace

MeshRenderer::MeshRenderer(QOpenGLFunctions_3_3_Core* gl) : gl_(gl) {
    background_ = buildProgram(shaders::kBackgroundVertex, shaders::kBackgroundFragment);
    gl_->glGenVertexArrays(1, &vao_);
    gl_->glGenVertexArrays(1, &emptyVao_);
    unsigned buffers[6];
    gl_->glGenBuffers(6, buffers);
    colorVbo_ = buffers[5];
    positionVbo_ = buffers[0];
    normalVbo_ = buffers[1];
    scalarVbo_ = buffers[2];
    triangleEbo_ = buffers[3];
    edgeEbo_ = buffers[4];

    gl_->glBindVertexArray(vao_);
    const unsigned vbos[4] = {positionVbo_, normalVbo_, scalarVbo_, colorVbo_};
    const int sizes[4] = {3, 3, 1, 3};
    for (unsigned i = 0; i < 4; ++i) {
        gl_->glBindBuffer(GL_ARRAY_BUFFER, vbos[i]);
        gl_->glEnableVertexAttribArray(i);
        gl_->glVertexAttribPointer(i, sizes[i], GL_FLOAT, GL_FALSE, 0, nullptr);
    }
    gl_->glBindVertexArray(0);

    const std::vector<unsigned char> ramp = heatColormapRgba(256);
    gl_->glGenTextures(1, &rampTexture_);
    gl_->glBindTexture(GL_TEXTURE_2D, rampTexture_);
    gl_->glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 256, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, ramp.data());
    gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl_->glBindTexture(GL_TEXTURE_2D, 0);
}

MeshRenderer::~MeshRenderer() {
    const unsigned buffers[6] = {positionVbo_, normalVbo_, scalarVbo_, triangleEbo_, edgeEbo_, colorVbo_};
    gl_->glDeleteBuffers(6, buffers);
    gl_->glDeleteVertexArrays(1, &vao_);
    gl_->glDeleteVertexArrays(1, &emptyVao_);
    gl_->glDeleteTextures(1, &rampTexture_);
}

void MeshRenderer::setLegacyPath(bool legacy) {
    useLegacy_ = legacy;
    surface_.setIncremental(!legacy);
}

// Built on first use: most renderers (thumbnails) only ever need the lit one.
QOpenGLShaderProgram& MeshRenderer::program(shaders::Surface variant) {
    if (useLegacy_) {
        if (!legacy_) legacy_ = buildProgram(shaders::kLegacySurfaceVertex, shaders::kLegacySurfaceFragment);
        return *legacy_;
    }
    auto& p = programs_[int(variant)];
    if (!p) p = buildProgram(shaders::surfaceVertex(variant), shaders::surfaceFragment(variant));
    return *p;
}

void MeshRenderer::setTopology(const RenderTopology& t) {
    vertexCount_ = t.vertices;
    cull_ = t.cull;
    surface_.setTopology(t.vertices, t.triangles);
    triangleIndexCount_ = t.triangles.size();
    edgeIndexCount_ = t.edges.size();
    // Element buffers bind to the VAO in core profile, so upload both with it bound.
    gl_->glBindVertexArray(vao_);
    gl_->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edgeEbo_);
    gl_->glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(t.edges.size() * 4), t.edges.data(), GL_STATIC_DRAW);
    gl_->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, triangleEbo_);
    gl_->glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(t.triangles.size() * 4), t.triangles.data(), GL_STATIC_DRAW);
    gl_->glBindVertexArray(0);
    // Streaming buffers: allocated once per topology, overwritten each frame.
    const GLsizeiptr bytes3 = GLsizeiptr(vertexCount_ * 3 * sizeof(float));
    gl_->glBindBuffer(GL_ARRAY_BUFFER, positionVbo_);
    gl_->glBufferData(GL_ARRAY_BUFFER, bytes3, nullptr, GL_STREAM_DRAW);
    gl_->glBindBuffer(GL_ARRAY_BUFFER, normalVbo_);
    gl_->glBufferData(GL_ARRAY_BUFFER, bytes3, nullptr, GL_STREAM_DRAW);
    setScalars({});
    setColors({});
}

void MeshRenderer::setColors(const std::vector<float>& colors) {
    hasColors_ = colors.size() == vertexCount_ * 3 && vertexCount_ > 0;
    std::vector<float> values(vertexCount_ * 3, 1.f);
    if (hasColors_) values = colors;
    gl_->glBindBuffer(GL_ARRAY_BUFFER, colorVbo_);
    gl_->glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(values.size() * sizeof(float)), values.data(), GL_STATIC_DRAW);
}

void MeshRenderer::setPositions(const float* positions) {
    if (vertexCount_ == 0) return;
    const std::vector<VertexRange>& changed = surface_.update(positions);
    const unsigned vbos[2] = {positionVbo_, normalVbo_};
    const float* data[2] = {surface_.positions().data(), surface_.normals().data()};
    for (int b = 0; b < 2; ++b) {
        gl_->glBindBuffer(GL_ARRAY_BUFFER, vbos[b]);
        for (const VertexRange& r : changed) {
            const std::size_t first = std::size_t(r.begin) * 3, count = std::size_t(r.end - r.begin) * 3;
            gl_->glBufferSubData(GL_ARRAY_BUFFER, GLintptr(first * sizeof(float)), GLsizeiptr(count * sizeof(float)),
                                 data[b] + first);
        }
    }
}

void MeshRenderer::setScalars(const std::vector<float>& scalars) {
    std::vector<float> values(vertexCount_, 0.f);
    std::copy_n(scalars.begin(), std::min(scalars.size(), values.size()), values.begin());
    gl_->glBindBuffer(GL_ARRAY_BUFFER, scalarVbo_);
    gl_->glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(values.size() * sizeof(float)), values.data(), GL_DYNAMIC_DRAW);
}

void MeshRenderer::drawBackground(const QColor& top, const QColor& bottom) {
    gl_->glDisable(GL_DEPTH_TEST);
    background_->bind();
    const glm::vec3 t = rgb(top), b = rgb(bottom);
    gl_->glUniform3fv(background_->uniformLocation("uTop"), 1, glm::value_ptr(t));
    gl_->glUniform3fv(background_->uniformLocation("uBottom"), 1, glm::value_ptr(b));
    gl_->glBindVertexArray(emptyVao_);
    gl_->glDrawArrays(GL_TRIANGLES, 0, 3);
    gl_->glBindVertexArray(0);
    background_->release();
    gl_->glEnable(GL_DEPTH_TEST);
}

void MeshRenderer::setCamera(QOpenGLShaderProgram& p, const glm::mat4& view, const glm::mat4& projection) {
    p.bind();
    gl_->glUniformMatrix4fv(p.uniformLocation("uView"), 1, GL_FALSE, glm::value_ptr(view));
    gl_->glUniformMatrix4fv(p.uniformLocation("uProjection"), 1, GL_FALSE, glm::value_ptr(projection));
}

void MeshRenderer::draw(const glm::mat4& view, const glm::mat4& projection, const RenderStyle& style) {
    if (!hasGeometry()) return;
    using shaders::Surface;
    gl_->glEnable(GL_DEPTH_TEST);
    gl_->glDepthFunc(GL_LEQUAL);
    const bool colors = hasColors_ && style.vertexColors;
    const Surface variant = style.shading == RenderStyle::Shading::Heat        ? Surface::Heat
                            : style.shading == RenderStyle::Shading::Highlight ? Surface::Highlight
                            : colors                                           ? Surface::LitColors
                                                                               : Surface::Lit;
    QOpenGLShaderProgram& surface = program(variant);
    setCamera(surface, view, projection);
    // uMode and uUseColors exist only in the legacy program (-1 elsewhere: GL ignores them).
    const int mode = variant == Surface::Heat ? 1 : variant == Surface::Highlight ? 2 : 0;
    gl_->glUniform1i(surface.uniformLocation("uMode"), mode);
    gl_->glUniform1i(surface.uniformLocation("uUseColors"), colors ? 1 : 0);
    const glm::vec3 base = rgb(style.base), accent = rgb(style.highlight);
    gl_->glUniform3fv(surface.uniformLocation("uBase"), 1, glm::value_ptr(base));
    gl_->glUniform3fv(surface.uniformLocation("uAccent"), 1, glm::value_ptr(accent));
    gl_->glUniform1f(surface.uniformLocation("uScalarScale"), style.scalarMax > 0 ? 1.f / style.scalarMax : 0.f);
    gl_->glActiveTexture(GL_TEXTURE0);
    gl_->glBindTexture(GL_TEXTURE_2D, rampTexture_);
    gl_->glUniform1i(surface.uniformLocation("uRamp"), 0);

    gl_->glBindVertexArray(vao_);
    if (style.wireframe) {  // push the surface back so the edges drawn on it win the depth test
        gl_->glEnable(GL_POLYGON_OFFSET_FILL);
        gl_->glPolygonOffset(1.f, 1.f);
    }
    if (cull_ != RenderTopology::Cull::None && style.cullHidden) {
        gl_->glEnable(GL_CULL_FACE);
        gl_->glCullFace(cull_ == RenderTopology::Cull::Back ? GL_BACK : GL_FRONT);
    }
    gl_->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, triangleEbo_);
    gl_->glDrawElements(GL_TRIANGLES, GLsizei(triangleIndexCount_), GL_UNSIGNED_INT, nullptr);
    gl_->glDisable(GL_CULL_FACE);
    if (style.wireframe) {
        gl_->glDisable(GL_POLYGON_OFFSET_FILL);
        const glm::vec3 wire = style.shading == RenderStyle::Shading::Heat ? glm::vec3(0.05f, 0.05f, 0.07f)
                                                                           : glm::vec3(0.16f, 0.18f, 0.22f);
        QOpenGLShaderProgram& flat = program(Surface::Flat);
        if (&flat != &surface) setCamera(flat, view, projection);
        gl_->glUniform1i(flat.uniformLocation("uMode"), 3);
        gl_->glUniform3fv(flat.uniformLocation("uBase"), 1, glm::value_ptr(wire));
        gl_->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edgeEbo_);
        gl_->glDrawElements(GL_LINES, GLsizei(edgeIndexCount_), GL_UNSIGNED_INT, nullptr);
    }
    // Restore the VAO's own element buffer binding for the next frame.
    gl_->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, triangleEbo_);
    gl_->glBindVertexArray(0);
    gl_->glBindTexture(GL_TEXTURE_2D, 0);
    gl_->glUseProgram(0);
}

}  // namespace parley::widgets
