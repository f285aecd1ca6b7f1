// The handout's mesh operations (§7: fill_color, fill_normal, transform_apply_*) done right, bounds and fitting,
// and procedural meshes for scenes and tests. Procedural meshes are CCW seen from outside, with positions, unit
// normals and uvs; sphere, cube and torus are closed (seam vertices have bit-identical positions).
#pragma once

#include "app/model.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <span>
#include <vector>

namespace app {

// How face normals are weighted when summed at a vertex. Area is the default (docs/conventions.md) (unnormalised cross
// products, so large faces count more); UnitAverage is the handout's (each face counts once).
enum class NormalWeighting { Area, UnitAverage };
// Which vertices share a normal. ByPosition treats vertices with bit-identical positions as one (a uv seam in an OBJ
// splits vertices but must not show in the shading); ByIndex keeps each index apart (a cube with split faces).
enum class NormalSharing { ByPosition, ByIndex };

void fill_color(Mesh& mesh, const raster::Color& color);
// Replaces mesh.normals with smooth vertex normals from the triangles. Degenerate and non-finite triangles do not
// contribute; a vertex that no face reaches gets (0, 0, 1), so every normal has unit length.
void compute_normals(Mesh& mesh, NormalWeighting weighting = NormalWeighting::Area,
                     NormalSharing sharing = NormalSharing::ByPosition);
// Faceted look: every triangle gets its own three vertices carrying its face normal (glTF's rule for primitives
// without NORMAL). Other streams are copied per corner.
void make_flat_shaded(Mesh& mesh);

// Positions by `m`, normals by its inverse transpose (renormalised), as the handout's §6.2 says normals transform.
void apply_transform(Mesh& mesh, const glm::mat4& m);
void apply_rotation(Mesh& mesh, const glm::vec3& axis, float angle_radians);
void apply_translation(Mesh& mesh, const glm::vec3& offset);
void apply_scale(Mesh& mesh, const glm::vec3& factors);
void apply_scale(Mesh& mesh, float factor);

struct Bounds {
    glm::vec3 min{INFINITY}, max{-INFINITY};
    bool empty() const { return !(min.x <= max.x); }
    glm::vec3 center() const { return 0.5f * (min + max); }
    glm::vec3 extent() const { return max - min; }
    void add(const glm::vec3& p);
};

// Non-finite positions are skipped. mesh_bounds is in model space; model_bounds in world space.
Bounds mesh_bounds(const Mesh& mesh);
Bounds model_bounds(const Model& model);

// docs/conventions.md, "Fit": the bounding-box centre goes to the origin and the farthest vertex to distance 1.
// Computed in double, so coordinates near the float limits (1e38) or denormal (1e-40) fit without inf or NaN. A mesh
// whose vertices all coincide is only centred. Returns false when there is no finite vertex (nothing changes).
bool auto_fit(Mesh& mesh);
// Fits the model as a whole in world space: node transforms are baked into the vertices (world_from_model becomes
// identity), cameras and lights move with the geometry.
bool auto_fit(Model& model);

// One mesh holding the whole model in world space (node transforms baked). A stream is kept only if every mesh has
// it, except colours: a mesh without them gets its material's base colour. The material is kept if all agree.
Mesh flatten(const Model& model);

// Triangulates one polygon (n >= 3 corners) by ear clipping in its best-fit plane (Newell's normal), so concave
// polygons come out right; the triangles keep the polygon's winding. Degenerate input (collinear or repeated
// corners) still gives n - 2 triangles, from a fan over what ear clipping could not cut. Indices into `polygon`.
std::vector<glm::uvec3> triangulate_polygon(std::span<const glm::vec3> polygon);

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
