// Bounding boxes and fitting: the bounds of a mesh or a model, and the fit that frames a model of any size.
#pragma once

#include "app/scene/model.h"

#include <glm/vec3.hpp>

#include <cmath>

namespace app {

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

}  // namespace app
