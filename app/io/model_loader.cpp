#include "app/io/model_loader.h"

#include "app/io/file_extension.h"
#include "app/io/gltf_loader.h"
#include "app/io/obj_loader.h"
#include "app/scene/error.h"
#include "app/scene/mesh_transform.h"

#include <algorithm>

namespace app {

bool is_model_file(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    return ext == ".obj" || ext == ".gltf" || ext == ".glb";
}

Model load_model(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    Model model;
    if (ext == ".obj") model = load_obj(path);
    else if (ext == ".gltf" || ext == ".glb") model = load_gltf(path);
    else throw InputError(path.string() + ": unsupported model format '" + ext + "' (use .obj, .gltf or .glb)");
    for (Mesh& mesh : model.meshes)
        if (mesh.normals.size() != mesh.positions.size() && !mesh.triangles.empty()) compute_normals(mesh);
    return model;
}

}  // namespace app
