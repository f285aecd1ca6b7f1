// Procedural meshes for scenes and tests. They are CCW seen from outside, with positions, unit normals and uvs;
// sphere, cube and torus are closed (seam vertices have bit-identical positions).
#pragma once

#include "app/scene/model.h"

namespace app {

// A sphere of radius `radius` around the origin: `stacks` rings of latitude (>= 2) and `slices` meridians (>= 3).
// u runs with longitude, v from the south pole (0) to the north pole (1).
Mesh make_uv_sphere(int stacks = 16, int slices = 32, float radius = 1.0f);
// The cube [-h, h]^3, h = size / 2, with 4 vertices per face (24 in all) so that each face has its own normal and
// uvs covering [0, 1]^2.
Mesh make_cube(float size = 2.0f);
// A square in the XZ plane at y = 0 facing +Y, [-h, h]^2, split into `divisions` x `divisions` quads.
Mesh make_plane(float size = 2.0f, int divisions = 1);
// A torus around the Y axis: ring radius `major_radius`, tube radius `minor_radius`.
Mesh make_torus(float major_radius = 1.0f, float minor_radius = 0.25f, int rings = 32, int sides = 16);

}  // namespace app
