// rendu as a library: load a scene or a model, or give meshes as arrays; set the camera; render a frame's colour and
// its exact buffers (docs/library.md). This header is the whole interface: it names no type of the pipeline, so that
// a program that includes it compiles in seconds and instantiates nothing, and links librendu alone
// (find_package(rendu CONFIG REQUIRED), target rendu::rendu).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rendu {

// What the library throws for bad input: the one-line message the command line gives for the same mistake (its
// option names included). A bug of rendu's own is a std::logic_error; running out of memory, std::bad_alloc.
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A triangle mesh as arrays, row after row: 3 floats a vertex for positions, normals and colours (linear RGB), 2 for
// uvs, 3 indices a triangle. Normals, uvs and colours may be left empty; missing normals are computed from the faces.
struct Mesh {
    std::vector<float> positions;
    std::vector<std::uint32_t> triangles;
    std::vector<float> normals;
    std::vector<float> uvs;
    std::vector<float> colors;
};

// What can be drawn: a scene file's content or a model file's, or meshes given as arrays. Cheap to copy (it shares its
// content, which does not change), and safe to render from several threads at once.
class Scene {
public:
    // A scene (.json) or a model file (.obj, .gltf, .glb). fit: move and scale the model to a radius-1 sphere at the
    // origin, as the command line does for a bare model file; off, the file's own coordinates stay, for poses that
    // are given in them. Throws Error naming the file.
    static Scene load(const std::string& path, bool fit = false);
    // Meshes in world coordinates. Throws Error for arrays of the wrong length, an index past the last vertex or a
    // coordinate that is not finite.
    static Scene from_meshes(const std::vector<Mesh>& meshes, bool fit = false);
    // The built-in scene that `rendu` shows when given no file.
    static Scene built_in();

    int width() const;   // the scene's own image size, used when a render does not give one
    int height() const;
    std::size_t mesh_count() const;
    std::size_t triangle_count() const;
    const std::string& name() const;  // the file, or "arrays", or "built-in"
    // What the loader left out or changed, one line each, as the command line prints them after "rendu: warning: ".
    const std::vector<std::string>& warnings() const;

private:
    struct Content;
    friend struct SceneAccess;  // the library's own way in
    explicit Scene(std::shared_ptr<const Content> content);
    std::shared_ptr<const Content> content_;
};

// OpenCV's pinhole camera: focal lengths and principal point in pixels, (0, 0) the centre of the top-left pixel.
// The structs here may gain fields between minor versions (the package's compatibility is SameMinorVersion).
struct Intrinsics {
    float fx = 0.0f, fy = 0.0f, cx = 0.0f, cy = 0.0f;
};

// A camera at `eye` looking at `target`, `up` towards the top of the image (OpenGL's gluLookAt).
struct LookAt {
    std::array<float, 3> eye{0.0f, 0.0f, 3.0f}, target{0.0f, 0.0f, 0.0f}, up{0.0f, 1.0f, 0.0f};
};

struct RenderOptions {
    int width = 0, height = 0;  // 0: the scene's own size
    // The camera: the scene's unless one of these is given, and at most one. orbit: azimuth and elevation in degrees,
    // distance, around the scene's target; pose: camera-to-world, 16 numbers row by row, in OpenCV's axes (x right,
    // y down, looking along +z), rigid.
    std::optional<std::array<float, 3>> orbit;
    std::optional<LookAt> look_at;
    std::optional<std::array<float, 16>> pose;
    std::optional<Intrinsics> intrinsics;  // unset: the scene's projection (its field of view)
    std::optional<float> near_plane, far_plane;
    std::string shading;  // "" (the scene's), "unlit", "flat", "gouraud", "phong" or "blinn"
    int msaa = 1;         // samples per pixel: 1, 2, 4, 8 or 16
    int threads = 0;      // 0: one per core
    // Buffers beside the colour: "depth", "normal", "position", "uv", "mesh_id", "triangle_id" (docs/aov.md).
    std::vector<std::string> aovs;
};

struct Stats {
    double ms = 0.0;  // the colour frame's time
    std::uint64_t triangles_in = 0, triangles_clipped = 0, triangles_culled = 0, triangles_drawn = 0, fragments_shaded = 0;
};

// A rendered frame, row-major, top row first. Only the buffers asked for are filled; the others are empty.
struct Frame {
    int width = 0, height = 0;
    std::vector<std::uint8_t> color;          // 3 bytes a pixel, RGB
    std::vector<float> depth;                 // 1 a pixel: linear view depth, +inf where no triangle shows
    std::vector<float> normal, position;      // 3 a pixel: view-space unit normal, world position; 0 where none
    std::vector<float> uv;                    // 2 a pixel
    std::vector<std::uint32_t> mesh_id, triangle_id;  // 1 a pixel; kNoId where none
    Stats stats;
};

inline constexpr std::uint32_t kNoId = 0xffffffffu;

// Renders one frame. Throws Error for a bad option (an unknown buffer or shading, a sample count, intrinsics that are
// not positive, a pose that is not rigid, a camera or clip plane out of range), with the command line's message: the
// options are checked by the command line's own parser, as --size, --camera, --pose, --intrinsics, --near, --far,
// --shading, --msaa, --threads and --aov.
Frame render(const Scene& scene, const RenderOptions& options = {});

}  // namespace rendu
