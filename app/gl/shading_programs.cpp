// One GLSL source per stage, specialised per mode by #defines, so that all modes share the same lighting code. The
// lighting is the handout's (docs/conventions.md, "Phong lighting"); test_glref_vs_gl holds it to shaders_cpu/:
// coverage identical, colours within one step.
#include "app/gl/shading_programs.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <array>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace app::gl {
namespace {

constexpr const char* kModeDefines[] = {"SHADING_UNLIT",   "SHADING_FLAT",  "SHADING_GOURAUD",  "SHADING_PHONG", "SHADING_BLINN",
                                        "SHADING_NORMALS", "SHADING_DEPTH", "SHADING_OVERDRAW", "SHADING_WIRE"};

constexpr const char* kLightingGlsl = R"glsl(
uniform float u_ka, u_kd, u_ks, u_shininess;
uniform vec3 u_light_position_view, u_light_color;
uniform vec3 u_terms;  // ambient, diffuse, specular: 1 on, 0 off (a product with 1.0 is exact)
uniform int u_two_sided;  // a double-sided material: each side lit with the normal facing it (MeshShaderBase)
uniform mat4 u_clip_from_view;

// MeshShaderBase::towards_eye: per vertex or face, where the facing is not known, the normal turned to the eye, whose
// ray runs from the origin (perspective) or along -Z (orthographic: clip w does not depend on z).
vec3 towards_eye(vec3 n, vec3 pos_view) {
    vec3 ray = u_clip_from_view[2][3] != 0.0 ? pos_view : vec3(0.0, 0.0, -1.0);
    return u_two_sided != 0 && dot(n, ray) > 0.0 ? -n : n;
}

// shaders_cpu/lighting.h: c = (Ka + Kd <n, uL>) c + Ks <s, t>^es, <a, b> = clamp(dot(a, b), 0, 1); the eye is the
// origin; the light colour scales the diffuse and specular terms, not the ambient one.
void handout_terms(vec3 n, vec3 pos_view, out float diffuse, out float specular) {
    vec3 to_light = normalize(u_light_position_view - pos_view);
    vec3 to_eye = normalize(-pos_view);
    diffuse = clamp(dot(n, to_light), 0.0, 1.0);
#ifdef SHADING_BLINN
    float specular_base = clamp(dot(n, normalize(to_light + to_eye)), 0.0, 1.0);
#else
    float specular_base = clamp(dot(reflect(-to_light, n), to_eye), 0.0, 1.0);
#endif
    // shaders_cpu's specular_power: GLSL leaves pow(0, es) undefined.
    specular = specular_base > 0.0 ? pow(specular_base, u_shininess) : (u_shininess > 0.0 ? 0.0 : 1.0);
}

vec3 handout_lighting(vec3 n, vec3 pos_view, vec3 albedo) {
    float diffuse, specular;
    handout_terms(n, pos_view, diffuse, specular);
    return u_terms.x * u_ka * albedo + u_terms.y * u_kd * diffuse * u_light_color * albedo
         + u_terms.z * u_ks * specular * u_light_color;
}

// phong_split, for a texel that comes later: c = albedo_scale * texel + specular.
void handout_lighting_split(vec3 n, vec3 pos_view, out vec3 albedo_scale, out vec3 specular_color) {
    float diffuse, specular;
    handout_terms(n, pos_view, diffuse, specular);
    albedo_scale = u_terms.x * u_ka + u_terms.y * u_kd * diffuse * u_light_color;
    specular_color = u_terms.z * u_ks * specular * u_light_color;
}

// A zero vector (a degenerate normal) stays zero instead of becoming NaN.
vec3 safe_normalize(vec3 v) {
    float length_squared = dot(v, v);
    return length_squared > 0.0 ? v / sqrt(length_squared) : vec3(0.0);
}

#ifdef SHADING_FLAT
#define FACE_CONSTANT flat
#else
#define FACE_CONSTANT VARYING
#endif
)glsl";

constexpr const char* kVertexGlsl = R"glsl(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_color;
layout(location = 3) in vec2 a_uv;
uniform mat4 u_view_from_model;
uniform mat3 u_normal_view_from_model;
uniform vec3 u_base_color;
uniform mat2 u_uv_matrix;  // the material's texture transform, as TextureBinding::transform
uniform vec2 u_uv_offset;
out Varyings {
    VARYING vec3 color;
    VARYING vec3 pos_view;
    VARYING vec3 normal_view;
    VARYING vec3 specular;
    VARYING vec2 uv;
} vs_out;

void main() {
    vec4 pos_view = u_view_from_model * vec4(a_position, 1.0);
    vec3 albedo = u_base_color * a_color;
    vs_out.pos_view = pos_view.xyz;
    vs_out.normal_view = safe_normalize(u_normal_view_from_model * a_normal);
    vs_out.specular = vec3(0.0);
    vs_out.uv = u_uv_offset + u_uv_matrix * a_uv;
#if defined(SHADING_GOURAUD) && defined(TEXTURED)
    vec3 albedo_scale;
    handout_lighting_split(towards_eye(vs_out.normal_view, vs_out.pos_view), vs_out.pos_view, albedo_scale, vs_out.specular);
    vs_out.color = albedo_scale * albedo;
#elif defined(SHADING_GOURAUD)
    vs_out.color = handout_lighting(towards_eye(vs_out.normal_view, vs_out.pos_view), vs_out.pos_view, albedo);
#else
    vs_out.color = albedo;
#endif
    gl_Position = u_clip_from_view * pos_view;
}
)glsl";

// Flat: one lighting evaluation per triangle (face normal from the winding, centroid, mean albedo), as FlatShader.
constexpr const char* kGeometryGlsl = R"glsl(
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in Varyings {
    VARYING vec3 color;
    VARYING vec3 pos_view;
    VARYING vec3 normal_view;
    VARYING vec3 specular;
    VARYING vec2 uv;
} gs_in[];
out Varyings {
    flat vec3 color;
    VARYING vec3 pos_view;
    VARYING vec3 normal_view;
    flat vec3 specular;
    VARYING vec2 uv;
} gs_out;

void main() {
    vec3 p0 = gs_in[0].pos_view, p1 = gs_in[1].pos_view, p2 = gs_in[2].pos_view;
    vec3 face_normal = towards_eye(safe_normalize(cross(p1 - p0, p2 - p0)), (p0 + p1 + p2) / 3.0);
    vec3 albedo_mean = (gs_in[0].color + gs_in[1].color + gs_in[2].color) / 3.0;
#ifdef TEXTURED
    vec3 albedo_scale, face_specular;
    handout_lighting_split(face_normal, (p0 + p1 + p2) / 3.0, albedo_scale, face_specular);
    vec3 face_color = albedo_scale * albedo_mean;
#else
    vec3 face_color = handout_lighting(face_normal, (p0 + p1 + p2) / 3.0, albedo_mean);
    vec3 face_specular = vec3(0.0);
#endif
    for (int i = 0; i < 3; ++i) {
        gl_Position = gl_in[i].gl_Position;
        gs_out.color = face_color;
        gs_out.pos_view = gs_in[i].pos_view;
        gs_out.normal_view = face_normal;
        gs_out.specular = face_specular;
        gs_out.uv = gs_in[i].uv;
        EmitVertex();
    }
    EndPrimitive();
}
)glsl";

constexpr const char* kFragmentGlsl = R"glsl(
in Varyings {
    FACE_CONSTANT vec3 color;
    VARYING vec3 pos_view;
    VARYING vec3 normal_view;
    FACE_CONSTANT vec3 specular;
    VARYING vec2 uv;
} fs_in;
uniform vec4 u_depth_abcd;  // DepthShader: distance = (a + b z) / (c + d z) of NDC z
uniform vec2 u_depth_range; // gray = (distance - lo) / (hi - lo)
uniform sampler2D u_texture;  // rows uploaded bottom first, so that v = 0 is the bottom row, as on the CPU
uniform vec3 u_wire_color;
layout(location = 0) out vec4 o_color;

void main() {
#ifdef TEXTURED
    vec3 texel = texture(u_texture, fs_in.uv).rgb;
#else
    vec3 texel = vec3(1.0);
#endif
#if defined(SHADING_UNLIT)
    vec3 c = texel * fs_in.color;
#elif defined(SHADING_GOURAUD) || defined(SHADING_FLAT)
    vec3 c = fs_in.color * texel + fs_in.specular;
#elif defined(SHADING_PHONG) || defined(SHADING_BLINN)
    vec3 n = safe_normalize(fs_in.normal_view);
    if (u_two_sided != 0 && !gl_FrontFacing) n = -n;  // MeshShaderBase::facing
    vec3 c = handout_lighting(n, fs_in.pos_view, texel * fs_in.color);
#elif defined(SHADING_NORMALS)
    vec3 c = safe_normalize(fs_in.normal_view) * 0.5 + 0.5;
#elif defined(SHADING_WIRE)
    vec3 c = u_wire_color;
#elif defined(SHADING_OVERDRAW)
    vec3 c = vec3(1.0 / 255.0, 0.0, 0.0);  // one 8-bit step, added by the blend: red counts fragments up to 255
#elif defined(SHADING_DEPTH)
    float z = 2.0 * gl_FragCoord.z - 1.0;
    float value = (u_depth_abcd.x + u_depth_abcd.y * z) / (u_depth_abcd.z + u_depth_abcd.w * z);
    vec3 c = vec3(clamp((value - u_depth_range.x) / (u_depth_range.y - u_depth_range.x), 0.0, 1.0));
#endif
    o_color = vec4(c, 1.0);
}
)glsl";

const char* stage_name(unsigned stage) {
    return stage == GL_VERTEX_SHADER ? "vertex" : stage == GL_GEOMETRY_SHADER ? "geometry" : "fragment";
}

}  // namespace

unsigned compile_shader(unsigned stage, const std::string& source, const std::string& who) {
    const GLuint shader = glCreateShader(stage);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        std::array<char, 4096> log{};
        glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
        glDeleteShader(shader);
        throw std::runtime_error(who + ": the " + stage_name(stage) + " shader does not compile: " + log.data());
    }
    return shader;
}

unsigned build_program(const ShadingProgram& program, const std::string& who) {
    const bool flat = program.mode == ShadingMode::Flat;
    // Flat's varyings keep the default qualifiers unless textured: then its uv follows the setting.
    const bool noperspective = program.affine && (!flat || program.textured);
    const std::string header = std::string("#version 330 core\n#define ") + kModeDefines[static_cast<int>(program.mode)] +
                               "\n#define VARYING " + (noperspective ? "noperspective" : "") + "\n" +
                               (program.textured ? "#define TEXTURED\n" : "");
    const std::string name = who + " (" + kModeDefines[static_cast<int>(program.mode)] + ")";
    const std::string vertex = header + kLightingGlsl + kVertexGlsl, fragment = header + kLightingGlsl + kFragmentGlsl;
    if (!flat) return compile_and_link({{GL_VERTEX_SHADER, vertex}, {GL_FRAGMENT_SHADER, fragment}}, name);
    return compile_and_link({{GL_VERTEX_SHADER, vertex}, {GL_FRAGMENT_SHADER, fragment},
                             {GL_GEOMETRY_SHADER, header + kLightingGlsl + kGeometryGlsl}}, name);
}

unsigned compile_and_link(std::initializer_list<StageSource> stages, const std::string& who) {
    std::vector<GLuint> compiled;
    try {
        for (const StageSource& stage : stages) compiled.push_back(compile_shader(stage.stage, stage.source, who));
    } catch (...) {  // the stages compiled so far go with the error
        for (GLuint stage : compiled) glDeleteShader(stage);
        throw;
    }
    const GLuint program = glCreateProgram();
    for (GLuint stage : compiled) glAttachShader(program, stage);
    glLinkProgram(program);
    for (GLuint stage : compiled) glDeleteShader(stage);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        std::array<char, 4096> log{};
        glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
        glDeleteProgram(program);
        throw std::runtime_error(who + ": the program does not link: " + log.data());
    }
    return program;
}

void check_gl(const std::string& who, const char* what) {
    if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
        char code[16];
        std::snprintf(code, sizeof code, "0x%04x", error);
        throw std::runtime_error(who + ", " + what + ": GL error " + code);
    }
}

}  // namespace app::gl
