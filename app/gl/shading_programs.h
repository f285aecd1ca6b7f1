// The OpenGL side of rendu: the GLSL of every shading mode, written to compute what shaders_cpu/ computes, and the
// compile, link and error checks. The viewer's OpenGL view, the frame presenter and the GL reference tests
// (tests/glref) all build their programs here. It needs OpenGL alone: nothing in app/, so that tests and benchmarks
// link it without the rest. A GL 3.3 core context must be current for every call.
#pragma once

#include <initializer_list>
#include <string>

namespace app::gl {

// Attribute locations, shared by the C++ side and every shading program.
inline constexpr unsigned kPositionLocation = 0, kNormalLocation = 1, kColorLocation = 2, kUvLocation = 3;

// Unlit to Blinn: rendu's shaders (shaders_cpu/); Normals and Depth: its debug views; Overdraw adds one 8-bit step
// of red per fragment (with additive blending); Wire draws in u_wire_color.
enum class ShadingMode { Unlit, Flat, Gouraud, Phong, Blinn, Normals, Depth, Overdraw, Wire };

struct ShadingProgram {
    ShadingMode mode = ShadingMode::Unlit;
    bool affine = false;    // screen-space varyings (`noperspective`), as the handout's perspective-correct off
    bool textured = false;  // albedo times u_texture's texel, as shaders_cpu/textured.h
};

// The program's uniforms (every one must be set: GL starts them at 0):
//   u_clip_from_view, u_view_from_model (mat4), u_normal_view_from_model (mat3, the inverse transpose),
//   u_ka, u_kd, u_ks, u_shininess, u_light_position_view, u_light_color, u_terms (ambient, diffuse, specular: 1 or 0),
//   u_two_sided (int), u_base_color, u_uv_matrix (mat2), u_uv_offset, u_texture, u_wire_color,
//   u_depth_abcd and u_depth_range (Depth: gray = ((a + b z) / (c + d z) - lo) / (hi - lo) of NDC z).
// Throws std::runtime_error naming `who` and the GL log when a stage does not compile or the program does not link.
unsigned build_program(const ShadingProgram& program, const std::string& who);

// One stage from source; throws std::runtime_error naming `who`, the stage and the log.
unsigned compile_shader(unsigned stage, const std::string& source, const std::string& who);
struct StageSource {
    unsigned stage;  // GL_VERTEX_SHADER, ...
    std::string source;
};
// Compiles the stages, links them and deletes them, on success or failure; throws std::runtime_error naming `who`
// and the log when a stage does not compile or the program does not link.
unsigned compile_and_link(std::initializer_list<StageSource> stages, const std::string& who);
// Throws std::runtime_error "who, what: GL error 0x0502" when glGetError reports one.
void check_gl(const std::string& who, const char* what);

}  // namespace app::gl
