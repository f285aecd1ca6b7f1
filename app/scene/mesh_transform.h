// The handout's mesh operations (§7: fill_color, fill_normal, transform_apply_*) done right: vertex colours, smooth and
// flat normals, transforms that carry normals by the inverse transpose, and flattening a model into one mesh.
#pragma once

#include "app/scene/model.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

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

// One mesh holding the whole model in world space (node transforms baked). A stream is kept only if every mesh has
// it, except colours: a mesh without them gets its material's base colour. The material is kept if all agree.
Mesh flatten(const Model& model);

}  // namespace app
