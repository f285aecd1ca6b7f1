// Fits run in double, so coordinates near the float limits (1e38) or denormal (1e-40) fit without inf or NaN.
#include "app/scene/mesh_bounds.h"

#include "app/scene/mesh_numerics.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace app {

using namespace mesh_numerics;

void Bounds::add(const glm::vec3& p) {
    if (!is_finite(p)) return;
    min = glm::min(min, p);
    max = glm::max(max, p);
}

Bounds mesh_bounds(const Mesh& mesh) {
    Bounds b;
    for (const glm::vec3& p : mesh.positions) b.add(p);
    return b;
}

Bounds model_bounds(const Model& model) {
    Bounds b;
    for (const Mesh& mesh : model.meshes) {
        const glm::dmat4 m(mesh.world_from_model);
        for (const glm::vec3& p : mesh.positions) {
            if (!is_finite(p)) continue;
            const glm::dvec4 q = m * glm::dvec4(to_double(p), 1.0);
            b.add(to_float(glm::dvec3(q) / (q.w != 0.0 ? q.w : 1.0)));
        }
    }
    return b;
}

namespace {

struct Fit {
    glm::dvec3 center{0.0};
    double scale = 1.0;
};

// Centre and scale over a set of double positions; false when none is finite.
template <class ForEach>
bool compute_fit(ForEach&& for_each_position, Fit& fit) {
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    bool any = false;
    for_each_position([&](const glm::dvec3& p) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return;
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
        any = true;
    });
    if (!any) return false;
    fit.center = 0.5 * (lo + hi);
    double farthest = 0.0;
    for_each_position([&](const glm::dvec3& p) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return;
        farthest = std::max(farthest, glm::length(p - fit.center));
    });
    fit.scale = farthest > 0.0 && std::isfinite(farthest) ? 1.0 / farthest : 1.0;
    return true;
}

}  // namespace

bool auto_fit(Mesh& mesh) {
    Fit fit;
    const auto each = [&](auto&& f) {
        for (const glm::vec3& p : mesh.positions) f(to_double(p));
    };
    if (!compute_fit(each, fit)) return false;
    for (glm::vec3& p : mesh.positions) p = to_float((to_double(p) - fit.center) * fit.scale);
    return true;
}

bool auto_fit(Model& model) {
    // Bake node transforms in double first, so the fit sees world space exactly.
    std::vector<std::vector<glm::dvec3>> world(model.meshes.size());
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        const glm::dmat4 xf(model.meshes[m].world_from_model);
        world[m].reserve(model.meshes[m].positions.size());
        for (const glm::vec3& p : model.meshes[m].positions) {
            const glm::dvec4 q = xf * glm::dvec4(to_double(p), 1.0);
            world[m].push_back(glm::dvec3(q) / (q.w != 0.0 ? q.w : 1.0));
        }
    }
    Fit fit;
    const auto each = [&](auto&& f) {
        for (const auto& positions : world)
            for (const glm::dvec3& p : positions) f(p);
    };
    if (!compute_fit(each, fit)) return false;
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        Mesh& mesh = model.meshes[m];
        for (std::size_t i = 0; i < mesh.positions.size(); ++i)
            mesh.positions[i] = to_float((world[m][i] - fit.center) * fit.scale);
        const NormalTransform normal_transform(mesh.world_from_model);
        for (glm::vec3& n : mesh.normals) n = normal_transform(n);
        if (determinant3(mesh.world_from_model) < 0.0)
            for (glm::uvec3& t : mesh.triangles) std::swap(t.y, t.z);
        mesh.world_from_model = glm::mat4(1.0f);
    }
    // Cameras and lights keep their orientation; their positions and distances scale with the scene.
    const auto move = [&](glm::mat4& world_from_local) {
        const glm::dvec3 p(world_from_local[3]);
        world_from_local[3] = glm::vec4(to_float((p - fit.center) * fit.scale), 1.0f);
    };
    const float s = to_float(fit.scale);
    for (CameraDesc& camera : model.cameras) {
        move(camera.world_from_camera);
        camera.znear *= s;
        camera.zfar *= s;
        camera.xmag *= s;
        camera.ymag *= s;
    }
    for (LightDesc& light : model.lights) {
        move(light.world_from_light);
        light.range *= s;
    }
    return true;
}

}  // namespace app
