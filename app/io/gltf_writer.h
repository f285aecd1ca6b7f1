// Writes a model as glTF 2.0 with tinygltf's writer: how rendu makes the glTF assets it ships.
#pragma once

#include "app/scene/model.h"
#include "app/scene/render_settings.h"

#include <string>
#include <vector>

namespace app {

struct GltfExport {
    std::string bytes;                  // the .glb (binary) or .gltf (JSON, buffers as data URIs) file
    std::vector<std::string> warnings;  // what the file leaves out
};

// Every mesh's triangles with its positions, normals, colours (COLOR_0) and uvs (flipped to glTF's v down), its
// material's base colour and sidedness, and its node matrix; `camera` as the file's camera 0 (perspective or
// orthographic, aspect width / height) and `light`, unless it is the headlight or in view space, as a
// KHR_lights_punctual point light. Textures, lines and points are left out, each with a warning.
GltfExport export_gltf(const Model& model, const CameraSettings& camera, const LightSettings& light, int width, int height,
                       bool binary);

}  // namespace app
