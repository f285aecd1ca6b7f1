// Draws a scene's 3D models into a framebuffer: picks the shader type from the settings once per mesh, then hands it
// to the templated pipeline (raster/draw.h).
#pragma once

#include "app/render_settings.h"
#include "app/scene.h"
#include "raster/framebuffer.h"

namespace app {

FrameStats render_3d(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings, raster::Framebuffer& frame);

}  // namespace app
