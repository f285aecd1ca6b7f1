// The one render function, shared by the viewer and headless mode: a scene, a camera and settings in, a frame out.
#pragma once

#include "app/scene/render_settings.h"
#include "app/scene/scene.h"
#include "raster/framebuffer.h"

namespace app {

// Resizes `frame` to the scene's size unless `keep_size`, clears it, draws the 2D primitives then the 3D models.
FrameStats render_frame(const Scene& scene, const CameraSettings& camera, const RenderSettings& settings,
                        raster::Framebuffer& frame, bool keep_size = false);

}  // namespace app
