#include "viewport/SurfaceShaders.h"

namespace parley::widgets::shaders {

namespace {

const char* kDefines[kSurfaceVariants] = {"#define LIT\n", "#define LIT\n#define COLORS\n", "#define HEAT\n",
                                          "#define HIGHLIGHT\n", "#define FLAT\n"};

const char* kVertex = R"(
#if defined(HEAT) || defined(HIGHLIGHT)
#define SCALAR
#endif
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in float aScalar;
layout(location = 3) in vec3 aColor;
uniform mat4 uView;
uniform mat4 uProjection;
#ifndef FLAT
out vec3 vNormal;
out vec3 vViewPosition;
#endif
#ifdef SCALAR
out float vScalar;
#endif
#ifdef COLORS
out vec3 vColor;
#endif
void main() {
    vec4 p = uView * vec4(aPosition, 1.0);
#ifndef FLAT
    vViewPosition = p.xyz;
    vNormal = mat3(uView) * aNormal;   // the view matrix is rigid
#endif
#ifdef SCALAR
    vScalar = aScalar;
#endif
#ifdef COLORS
    vColor = aColor;
#endif
    gl_Position = uProjection * p;
}
)";

// Lights live in view space so the face is always lit from the viewer's upper left.
const char* kFragment = R"(
#if defined(HEAT) || defined(HIGHLIGHT)
#define SCALAR
#endif
#ifndef FLAT
in vec3 vNormal;
in vec3 vViewPosition;
#endif
#ifdef SCALAR
in float vScalar;
#endif
#ifdef COLORS
in vec3 vColor;
#endif
uniform vec3 uBase;
uniform vec3 uAccent;
uniform float uScalarScale;
uniform sampler2D uRamp;
out vec4 fragColor;
void main() {
#ifdef FLAT
    fragColor = vec4(uBase, 1.0);
#else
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
#ifdef HEAT
    vec3 albedo = texture(uRamp, vec2(clamp(vScalar * uScalarScale, 0.0, 1.0), 0.5)).rgb;
    fragColor = vec4(albedo * (0.45 + 0.45 * diffuse + 0.15 * fillTerm) + 0.05 * rim, 1.0);
#else
#if defined(COLORS)
    vec3 albedo = vColor;
#elif defined(HIGHLIGHT)
    vec3 albedo = mix(uBase, uAccent, clamp(vScalar, 0.0, 1.0) * 0.75);
#else
    vec3 albedo = uBase;
#endif
    vec3 h = normalize(key + v);
    float spec = pow(max(dot(n, h), 0.0), 48.0) * 0.22;
    vec3 c = albedo * (ambient + 0.80 * diffuse + 0.30 * fillTerm) + vec3(spec) + rim * vec3(0.16, 0.20, 0.28);
    fragColor = vec4(pow(c, vec3(0.95)), 1.0);
#endif
#endif
}
)";

QByteArray withDefines(Surface variant, const char* body) {
    return QByteArray("#version 330 core\n") + kDefines[int(variant)] + body;
}

}  // namespace

QByteArray surfaceVertex(Surface variant) { return withDefines(variant, kVertex); }
QByteArray surfaceFragment(Surface variant) { return withDefines(variant, kFragment); }

const char* const kLegacySurfaceVertex = R"(#version 330 core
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
    vNormal = mat3(uView) * aNormal;
    vScalar = aScalar;
    gl_Position = uProjection * p;
}
)";

const char* const kLegacySurfaceFragment = R"(#version 330 core
in vec3 vNormal;
in vec3 vViewPosition;
in float vScalar;
in vec3 vColor;
uniform int uMode;
uniform int uUseColors;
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

const char* const kBackgroundVertex = R"(#version 330 core
out vec2 vUv;
void main() {
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    vUv = p;
    gl_Position = vec4(p * 2.0 - 1.0, 0.999, 1.0);
}
)";

const char* const kBackgroundFragment = R"(#version 330 core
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

}  // namespace parley::widgets::shaders
