#include "app/io/gltf_writer.h"

#include "app/scene/camera.h"
#include "app/scene/error.h"

#include <tiny_gltf.h>

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include <cstring>
#include <sstream>
#include <type_traits>

namespace app {
namespace {

// Appends `values` to buffer 0 as one buffer view and one accessor; returns the accessor's index.
template <class T>
int add_accessor(tinygltf::Model& g, const std::vector<T>& values, int component_type, int type, int target,
                 bool with_bounds = false) {
    std::vector<unsigned char>& data = g.buffers[0].data;
    while (data.size() % 4 != 0) data.push_back(0);  // every component here is 4 bytes: keep accessors aligned
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = values.size() * sizeof(T);
    view.target = target;
    const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
    data.insert(data.end(), bytes, bytes + view.byteLength);
    g.bufferViews.push_back(view);

    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(g.bufferViews.size()) - 1;
    accessor.componentType = component_type;
    accessor.type = type;
    accessor.count = values.size();  // one element per value: T is the accessor's whole element type
    if constexpr (!std::is_integral_v<T>) {
        if (with_bounds) {  // POSITION needs min and max
            constexpr int n = static_cast<int>(sizeof(T) / sizeof(float));
            std::vector<double> lo(n, INFINITY), hi(n, -INFINITY);
            for (const T& v : values)
                for (int c = 0; c < n; ++c) {
                    lo[c] = std::min(lo[c], static_cast<double>(v[c]));
                    hi[c] = std::max(hi[c], static_cast<double>(v[c]));
                }
            accessor.minValues = lo;
            accessor.maxValues = hi;
        }
    }
    g.accessors.push_back(accessor);
    return static_cast<int>(g.accessors.size()) - 1;
}

std::vector<double> to_doubles(const glm::mat4& m) {
    const float* p = glm::value_ptr(m);
    return std::vector<double>(p, p + 16);
}

}  // namespace

GltfExport export_gltf(const Model& model, const CameraSettings& camera, const LightSettings& light, int width, int height,
                       bool binary) {
    GltfExport out;
    tinygltf::Model g;
    g.asset.version = "2.0";
    g.asset.generator = "rendu";
    g.buffers.emplace_back();
    tinygltf::Scene scene;

    for (const Material& m : model.materials) {
        tinygltf::Material material;
        material.name = m.name;
        material.pbrMetallicRoughness.baseColorFactor = {m.base_color.r, m.base_color.g, m.base_color.b, m.opacity};
        material.pbrMetallicRoughness.metallicFactor = 0.0;  // a dielectric: closest to the handout's Phong
        material.doubleSided = m.double_sided;
        if (m.base_color_texture >= 0) out.warnings.push_back("material '" + m.name + "': its texture is left out");
        g.materials.push_back(material);
    }

    for (const Mesh& mesh : model.meshes) {
        if (!mesh.lines.empty() || !mesh.points.empty())
            out.warnings.push_back("mesh '" + mesh.name + "': its lines and points are left out");
        // As the pipeline reads a mesh: a stream counts only with one value per position, an index only in range.
        const std::size_t n = mesh.positions.size();
        std::vector<std::uint32_t> indices;
        indices.reserve(mesh.triangles.size() * 3);
        for (const glm::uvec3& t : mesh.triangles)
            if (t.x < n && t.y < n && t.z < n) indices.insert(indices.end(), {t.x, t.y, t.z});
        if (indices.empty()) continue;
        tinygltf::Primitive primitive;
        primitive.mode = TINYGLTF_MODE_TRIANGLES;
        primitive.material = model.material_of(mesh) ? mesh.material : -1;
        primitive.attributes["POSITION"] =
            add_accessor(g, mesh.positions, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
        if (mesh.normals.size() == n)
            primitive.attributes["NORMAL"] =
                add_accessor(g, mesh.normals, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER);
        if (mesh.colors.size() == n)
            primitive.attributes["COLOR_0"] =
                add_accessor(g, mesh.colors, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER);
        if (mesh.uvs.size() == n) {
            std::vector<glm::vec2> flipped(mesh.uvs);
            for (glm::vec2& uv : flipped) uv.y = 1.0f - uv.y;  // rendu's v is up, glTF's down
            primitive.attributes["TEXCOORD_0"] =
                add_accessor(g, flipped, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, TINYGLTF_TARGET_ARRAY_BUFFER);
        }
        primitive.indices = add_accessor(g, indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                                         TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        tinygltf::Mesh m;
        m.name = mesh.name;
        m.primitives.push_back(primitive);
        g.meshes.push_back(m);

        tinygltf::Node node;
        node.name = mesh.name;
        node.mesh = static_cast<int>(g.meshes.size()) - 1;
        if (mesh.world_from_model != glm::mat4(1.0f)) node.matrix = to_doubles(mesh.world_from_model);
        g.nodes.push_back(node);
        scene.nodes.push_back(static_cast<int>(g.nodes.size()) - 1);
    }

    // The camera: its node places it, looking down its -Z, as the view matrix's inverse does.
    tinygltf::Camera c;
    if (camera.perspective) {
        c.type = "perspective";
        c.perspective.yfov = glm::radians(static_cast<double>(camera.fov_deg));
        c.perspective.aspectRatio = static_cast<double>(width) / height;
        c.perspective.znear = camera.near_plane;
        c.perspective.zfar = camera.far_plane;
    } else {
        c.type = "orthographic";
        c.orthographic.ymag = static_cast<double>(camera.ortho_height) / 2.0;
        c.orthographic.xmag = c.orthographic.ymag * width / height;
        c.orthographic.znear = camera.near_plane;
        c.orthographic.zfar = camera.far_plane;
    }
    g.cameras.push_back(c);
    tinygltf::Node camera_node;
    camera_node.name = "camera";
    camera_node.camera = 0;
    camera_node.matrix = to_doubles(glm::inverse(view_from_world(camera)));
    g.nodes.push_back(camera_node);
    scene.nodes.push_back(static_cast<int>(g.nodes.size()) - 1);

    if (!light.headlight && !light.view_space) {
        tinygltf::Light l;
        l.name = "light";
        l.type = "point";
        l.color = {light.color.r, light.color.g, light.color.b};
        g.lights.push_back(l);
        tinygltf::Node light_node;
        light_node.name = "light";
        light_node.translation = {light.position.x, light.position.y, light.position.z};
        tinygltf::Value::Object reference;
        reference["light"] = tinygltf::Value(0);
        light_node.extensions["KHR_lights_punctual"] = tinygltf::Value(reference);
        g.nodes.push_back(light_node);
        scene.nodes.push_back(static_cast<int>(g.nodes.size()) - 1);
        g.extensionsUsed.push_back("KHR_lights_punctual");
    } else {
        out.warnings.push_back(light.headlight ? "the headlight is left out (a reader's own default)"
                                               : "the view-space light is left out (glTF lights are in the scene)");
    }

    g.scenes.push_back(scene);
    g.defaultScene = 0;
    tinygltf::TinyGLTF writer;
    std::ostringstream stream;
    if (!writer.WriteGltfSceneToStream(&g, stream, !binary, binary)) throw InputError("tinygltf could not write the model");
    out.bytes = stream.str();
    return out;
}

}  // namespace app
