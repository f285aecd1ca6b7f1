// The cameras and lights a model file brings (glTF cameras, KHR_lights_punctual) as rendu's camera and light.
#pragma once

#include "app/scene/model.h"
#include "app/scene/render_settings.h"

#include <string>

namespace app {

// A look-at camera from the file camera's eye, looking down its -Z with its +Y up. Its target is the point on that
// axis nearest the model's centre (so that orbiting it from the viewer turns about the model); the image keeps its
// own aspect ratio. A glTF perspective camera without zfar (infinite) gets far = 1e6 near.
CameraSettings camera_from_file(const CameraDesc& camera, const Model& model);
// Whether `camera` is still camera_from_file(c, ...) as to eye, up and lens (the viewer's "file camera" label; no
// model scan, so it can run every frame).
bool looks_through(const CameraSettings& camera, const CameraDesc& c);

// rendu's one point light from a file light, in world space. A point or spot light sits at its position (a spot's
// cone is not modelled); a directional light becomes a point 1e5 model radii away against its direction, whose rays
// are parallel to float rounding. The colour is the light's colour: intensity and range are not modelled, because
// the handout's Phong has no falloff. `note` says what was left out, empty when nothing was.
LightSettings light_from_file(const LightDesc& light, const Model& model, std::string& note);

// Uses the file's first light, if it has one, in place of the headlight. Returns a warning to show, or empty.
std::string use_file_light(Model& model, LightSettings& light);

}  // namespace app
