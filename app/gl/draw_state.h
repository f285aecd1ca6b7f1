// The fixed-function state of a draw that stands for rendu's pipeline (docs/gl_reference.md), set in one place for
// the viewer's OpenGL view and the GL reference tests, so that both draw under the same rules.
#pragma once

namespace app::gl {

struct DrawState {
    bool overdraw = false;    // count fragments: additive blending, depth test off, no culling
    bool depth_test = true;   // GL_LESS, depth written
    bool cull_back = false;   // counter-clockwise triangles are front faces
    bool wireframe = false;   // glPolygonMode(GL_LINE)
    bool multisample = false;
};

// Depth range [0, 1], GL_LESS, no dither, no scissor, every colour channel written, CCW front faces, and `state`.
// A GL 3.3 core context must be current.
void apply_draw_state(const DrawState& state);

}  // namespace app::gl
