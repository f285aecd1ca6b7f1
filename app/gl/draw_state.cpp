#include "app/gl/draw_state.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

namespace app::gl {

void apply_draw_state(const DrawState& state) {
    glDisable(GL_SCISSOR_TEST);
    glDepthRange(0.0, 1.0);
    // Overdraw: every fragment counts and no depth is written, as on the CPU with its depth test off.
    if (state.depth_test && !state.overdraw) glEnable(GL_DEPTH_TEST);
    else glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_DITHER);
    if (state.overdraw) {
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(GL_ONE, GL_ONE);  // 8-bit unorm sums saturate at 255, as the CPU's count does
    } else {
        glDisable(GL_BLEND);
    }
    if (state.multisample) glEnable(GL_MULTISAMPLE);
    else glDisable(GL_MULTISAMPLE);
    glPolygonMode(GL_FRONT_AND_BACK, state.wireframe ? GL_LINE : GL_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glFrontFace(GL_CCW);
    if (state.cull_back && !state.overdraw) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
    } else {
        glDisable(GL_CULL_FACE);
    }
}

}  // namespace app::gl
