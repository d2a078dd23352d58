#include "viewport/MeshRenderer.h"

#include <QOpenGLFunctions_3_3_Core>
#include <glm/gtc/type_ptr.hpp>

#include "viewport/Colormap.h"

namespace parley::widgets {
namespace {

const char* kSurfaceVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in float aScalar;
layout(location = 3) in vec3 aColor;
uniform mat4 uView;
uniform mat4 uProjection;
out vec3 vNormal;
out vec3 vViewPosition;
out float vScalar;
out vec3 vColor;
void main() {
    vColor = aColor;
    vec4 p = uView * vec4(aPosition, 1.0);
    vViewPosition = p.xyz;
    vNormal = mat3(uView) * aNormal;   // the view matrix is rigid
    vScalar = aScalar;
    gl_Position = uProjection * p;
}
)";

// Lights live in view space so the face is always lit from the viewer's upper left.
const char* kSurfaceFragment = R"(#version 330 core
in vec3 vNormal;
in vec3 vViewPosition;
in float vScalar;
in vec3 vColor;
uniform int uMode;
uniform int uUseColors;          // 0 lit, 1 heat, 2 highlight, 3 flat colour (wireframe)
uniform vec3 uBase;
uniform vec3 uAccent;
uniform float uScalarScale;
uniform sampler2D uRamp;
out vec4 fragColor;
void main() {
    if (uMode == 3) { fragColor = vec4(uBase, 1.0); return; }
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing) n = -n;
    vec3 v = normalize(-vViewPosition);
    vec3 key = normalize(vec3(-0.45, 0.55, 0.75));
    vec3 fill = normalize(vec3(0.70, 0.05, 0.55));
    float diffuse = max(dot(n, key), 0.0);
    float fillTerm = max(dot(n, fill), 0.0);
    float hemi = 0.5 + 0.5 * n.y;
    vec3 ambient = mix(vec3(0.10, 0.10, 0.12), vec3(0.24, 0.24, 0.27), hemi);
    float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0);
    if (uMode == 1) {
        vec3 albedo = texture(uRamp, vec2(clamp(vScalar * uScalarScale, 0.0, 1.0), 0.5)).rgb;
        fragColor = vec4(albedo * (0.45 + 0.45 * diffuse + 0.15 * fillTerm) + 0.05 * rim, 1.0);
        return;
    }
    vec3 albedo = uUseColors == 1 ? vColor : uBase;
    if (uMode == 2) albedo = mix(uBase, uAccent, clamp(vScalar, 0.0, 1.0) * 0.75);
    vec3 h = normalize(key + v);
    float spec = pow(max(dot(n, h), 0.0), 48.0) * 0.22;
    vec3 c = albedo * (ambient + 0.80 * diffuse + 0.30 * fillTerm) + vec3(spec) + rim * vec3(0.16, 0.20, 0.28);
    fragColor = vec4(pow(c, vec3(0.95)), 1.0);
}
)";

const char* kBackgroundVertex = R"(#version 330 core
out vec2 vUv;
void main() {
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    vUv = p;
    gl_Position = vec4(p * 2.0 - 1.0, 0.999, 1.0);
}
)";

const char* kBackgroundFragment = R"(#version 330 core
in vec2 vUv;
uniform vec3 uTop;
uniform vec3 uBottom;
out vec4 fragColor;
void main() {
    vec3 c = mix(uBottom, uTop, clamp(vUv.y, 0.0, 1.0));
    float vignette = 1.0 - 0.25 * dot(vUv - 0.5, vUv - 0.5);
    fragColor = vec4(c * vignette, 1.0);
}
)";

glm::vec3 rgb(const QColor& c) { return {float(c.redF()), float(c.greenF()), float(c.blueF())}; }

std::unique_ptr<QOpenGLShaderProgram> buildProgram(const char* vs, const char* fs) {
    auto p = std::make_unique<QOpenGLShaderProgram>();
    if (!p->addShaderFromSourceCode(QOpenGLShader::Vertex, vs) || !p->addShaderFromSourceCode(QOpenGLShader::Fragment, fs) ||
        !p->link())
        qWarning("Parley viewport: shader build failed: %s", qPrintable(p->log()));
    return p;
}

}  // namespace

MeshRenderer::MeshRenderer(QOpenGLFunctions_3_3_Core* gl) : gl_(gl) {
    surface_ = buildProgram(kSurfaceVertex, kSurfaceFragment);
    background_ = buildProgram(kBackgroundVertex, kBackgroundFragment);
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

void MeshRenderer::setTopology(const RenderTopology& t) {
    vertexCount_ = t.vertices;
    cull_ = t.cull;
    triangles_ = t.triangles;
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
    positions_.assign(positions, positions + vertexCount_ * 3);
    computeVertexNormals(positions, vertexCount_, triangles_, normals_);
    const GLsizeiptr bytes = GLsizeiptr(vertexCount_ * 3 * sizeof(float));
    gl_->glBindBuffer(GL_ARRAY_BUFFER, positionVbo_);
    gl_->glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, positions_.data());
    gl_->glBindBuffer(GL_ARRAY_BUFFER, normalVbo_);
    gl_->glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, normals_.data());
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

void MeshRenderer::draw(const glm::mat4& view, const glm::mat4& projection, const RenderStyle& style) {
    if (!hasGeometry()) return;
    gl_->glEnable(GL_DEPTH_TEST);
    gl_->glDepthFunc(GL_LEQUAL);
    surface_->bind();
    gl_->glUniformMatrix4fv(surface_->uniformLocation("uView"), 1, GL_FALSE, glm::value_ptr(view));
    gl_->glUniformMatrix4fv(surface_->uniformLocation("uProjection"), 1, GL_FALSE, glm::value_ptr(projection));
    const int mode = style.shading == RenderStyle::Shading::Heat ? 1 : style.shading == RenderStyle::Shading::Highlight ? 2 : 0;
    gl_->glUniform1i(surface_->uniformLocation("uMode"), mode);
    gl_->glUniform1i(surface_->uniformLocation("uUseColors"), hasColors_ && style.vertexColors ? 1 : 0);
    const glm::vec3 base = rgb(style.base), accent = rgb(style.highlight);
    gl_->glUniform3fv(surface_->uniformLocation("uBase"), 1, glm::value_ptr(base));
    gl_->glUniform3fv(surface_->uniformLocation("uAccent"), 1, glm::value_ptr(accent));
    gl_->glUniform1f(surface_->uniformLocation("uScalarScale"), style.scalarMax > 0 ? 1.f / style.scalarMax : 0.f);
    gl_->glActiveTexture(GL_TEXTURE0);
    gl_->glBindTexture(GL_TEXTURE_2D, rampTexture_);
    gl_->glUniform1i(surface_->uniformLocation("uRamp"), 0);

    gl_->glBindVertexArray(vao_);
    if (style.wireframe) {   // push the surface back so the edges drawn on it win the depth test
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
        gl_->glUniform1i(surface_->uniformLocation("uMode"), 3);
        gl_->glUniform3fv(surface_->uniformLocation("uBase"), 1, glm::value_ptr(wire));
        gl_->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edgeEbo_);
        gl_->glDrawElements(GL_LINES, GLsizei(edgeIndexCount_), GL_UNSIGNED_INT, nullptr);
    }
    // Restore the VAO's own element buffer binding for the next frame.
    gl_->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, triangleEbo_);
    gl_->glBindVertexArray(0);
    gl_->glBindTexture(GL_TEXTURE_2D, 0);
    surface_->release();
}

}  // namespace parley::widgets
