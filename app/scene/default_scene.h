// The built-in scene, so that rendu runs with nothing but the repository.
#pragma once

#include "app/scene/scene.h"

namespace app {

Scene default_scene();

}  // namespace app
