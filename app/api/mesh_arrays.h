// A mesh given as arrays (rendu::Mesh, from C++ or numpy) as the app's Mesh: every length, index and value checked,
// since they come from a program, not a file that a loader has already held to its format (tests/fuzz/fuzz_mesh_arrays.cpp).
#pragma once

#include "app/scene/model.h"
#include "rendu/rendu.h"

#include <cstddef>

namespace app {

// Throws rendu::Error naming "mesh `index`" and the array at fault. Missing normals are computed from the faces.
Mesh mesh_from_arrays(const rendu::Mesh& arrays, std::size_t index);

}  // namespace app
