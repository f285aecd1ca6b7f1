// Fixed-function state of a draw: culling, depth, interpolation, threads. Runtime flags are resolved once per draw
// into template parameters, never tested per pixel.
#pragma once

namespace raster {

enum class Cull { None, Back };

struct PipelineState {
    Cull cull = Cull::Back;           // counter-clockwise is the front face, as in OpenGL and glTF
    bool depth_test = true;           // less-than on window depth, and depth writes
    bool perspective_correct = true;  // false: screen-space (affine) varyings, as the handout
    int threads = 1;
};

// Each input triangle ends up in exactly one of: dropped by clipping (wholly outside, or non-finite), culled (back
// face or zero area), drawn. triangles_clipped also counts those the clipper cut, which are then culled or drawn.
struct DrawStats {
    unsigned long long triangles_in = 0, triangles_clipped = 0, triangles_culled = 0, triangles_drawn = 0;
    unsigned long long fragments_shaded = 0;

    DrawStats& operator+=(const DrawStats& o) {
        triangles_in += o.triangles_in;
        triangles_clipped += o.triangles_clipped;
        triangles_culled += o.triangles_culled;
        triangles_drawn += o.triangles_drawn;
        fragments_shaded += o.fragments_shaded;
        return *this;
    }
};

}  // namespace raster
