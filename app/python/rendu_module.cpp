// The Python module `rendu` over librendu's interface (include/rendu/rendu.h): numpy arrays in and out, the GIL
// released while a frame renders, rendu::Error raised as rendu.Error with the command line's message (docs/library.md).
#include "rendu/rendu.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace py = pybind11;

namespace {

std::string shape_of(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
    return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string describe(const py::array& a) { return "shape " + shape_of(a) + " " + py::str(a.dtype()).cast<std::string>(); }

bool is_real(const py::array& a) {
    const char kind = a.dtype().kind();
    return kind == 'f' || kind == 'i' || kind == 'u';
}

// An (N, width) array of real numbers as floats, row after row; None gives an empty vector.
std::vector<float> float_rows(const py::object& value, py::ssize_t width, const char* name) {
    if (value.is_none()) return {};
    const py::array a = py::array::ensure(value);
    if (!a) throw py::type_error(std::string(name) + ": expected a numpy array (or a nested sequence) of shape (N, " + std::to_string(width) + ")");
    if (a.ndim() != 2 || a.shape(1) != width || !is_real(a))
        throw py::value_error(std::string(name) + ": expected an (N, " + std::to_string(width) + ") array of numbers, got " + describe(a));
    const auto floats = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(a);
    return {floats.data(), floats.data() + floats.size()};
}

std::vector<std::uint32_t> index_rows(const py::object& value) {
    const py::array a = py::array::ensure(value);
    if (!a) throw py::type_error("triangles: expected a numpy array (or a nested sequence) of shape (M, 3)");
    if (a.size() == 0) return {};  // no triangle, however the empty array is shaped
    const char kind = a.dtype().kind();
    if (a.ndim() != 2 || a.shape(1) != 3 || !(kind == 'i' || kind == 'u'))
        throw py::value_error("triangles: expected an (M, 3) integer array, got " + describe(a));
    std::vector<std::uint32_t> out(static_cast<std::size_t>(a.size()));
    const auto take = [&](auto typed) {
        for (py::ssize_t i = 0; i < typed.size(); ++i) {
            const auto v = typed.data()[i];
            if (v < 0 || static_cast<std::uint64_t>(v) > 0xfffffffeull)
                throw py::value_error("triangles: index " + std::to_string(v) + " of triangle " + std::to_string(i / 3) + " is not a vertex index");
            out[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(v);
        }
    };
    if (kind == 'u') take(py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>::ensure(a));
    else take(py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a));
    return out;
}

// A vector handed to numpy without a copy: the array owns it through a capsule.
template <class T>
py::array adopt(std::vector<T>&& v, std::vector<py::ssize_t> shape) {
    auto* owned = new std::vector<T>(std::move(v));
    py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
    return py::array_t<T>(shape, owned->data(), free_when_done);
}

// A flat sequence of N numbers, as a tuple, a list or a 1-D array gives them.
template <std::size_t N>
std::array<float, N> n_numbers(const py::object& value, const char* name, const char* what) {
    const py::array a = py::array::ensure(value);
    if (!a || a.ndim() != 1 || a.shape(0) != static_cast<py::ssize_t>(N) || !is_real(a))
        throw py::value_error(std::string(name) + ": expected " + what + (a ? ", got " + describe(a) : std::string()));
    const auto numbers = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
    std::array<float, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = static_cast<float>(numbers.data()[i]);
    return out;
}

float one_number(const py::object& value, const char* name) {
    if (!py::isinstance<py::float_>(value) && !py::isinstance<py::int_>(value) && !py::array::check_(value))
        throw py::type_error(std::string(name) + ": expected a number, got " + py::str(py::type::of(value).attr("__name__")).cast<std::string>());
    return n_numbers<1>(py::array::ensure(value).reshape({1}), name, "a number")[0];
}

py::dict render(const rendu::Scene& scene, int width, int height, const py::object& intrinsics, const py::object& pose, const py::object& orbit,
                const py::object& look_at,
                const py::object& near_plane, const py::object& far_plane, const std::string& shading, int msaa, int threads,
                const std::vector<std::string>& aovs) {
    rendu::RenderOptions o;
    o.width = width;
    o.height = height;
    if (!intrinsics.is_none()) {
        const auto k = n_numbers<4>(intrinsics, "intrinsics", "4 numbers (fx, fy, cx, cy) in pixels");
        o.intrinsics = rendu::Intrinsics{k[0], k[1], k[2], k[3]};
    }
    if (!pose.is_none()) {
        const py::array a = py::array::ensure(pose);
        if (!a || a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4 || !is_real(a))
            throw py::value_error("pose: expected a 4x4 camera-to-world matrix" + (a ? ", got " + describe(a) : std::string()));
        o.pose = n_numbers<16>(a.attr("reshape")(16), "pose", "a 4x4 camera-to-world matrix");
    }
    if (!orbit.is_none()) o.orbit = n_numbers<3>(orbit, "orbit", "3 numbers (azimuth and elevation in degrees, distance)");
    if (!look_at.is_none()) {
        const py::array a = py::array::ensure(look_at);
        if (!a || a.ndim() != 2 || (a.shape(0) != 2 && a.shape(0) != 3) || a.shape(1) != 3 || !is_real(a))
            throw py::value_error("look_at: expected (eye, target) or (eye, target, up), each 3 numbers" + (a ? ", got " + describe(a) : std::string()));
        const auto rows = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
        rendu::LookAt l;
        for (int i = 0; i < 3; ++i) {
            l.eye[i] = static_cast<float>(rows.at(0, i));
            l.target[i] = static_cast<float>(rows.at(1, i));
            if (a.shape(0) == 3) l.up[i] = static_cast<float>(rows.at(2, i));
        }
        o.look_at = l;
    }
    if (!near_plane.is_none()) o.near_plane = one_number(near_plane, "near");
    if (!far_plane.is_none()) o.far_plane = one_number(far_plane, "far");
    o.shading = shading;
    o.msaa = msaa;
    o.threads = threads;
    o.aovs = aovs;
    rendu::Frame f;
    {
        py::gil_scoped_release released;  // other Python threads run while this frame renders
        f = rendu::render(scene, o);
    }
    const py::ssize_t h = f.height, w = f.width;
    py::dict out;
    out["color"] = adopt(std::move(f.color), {h, w, 3});
    if (!f.depth.empty()) out["depth"] = adopt(std::move(f.depth), {h, w});
    if (!f.normal.empty()) out["normal"] = adopt(std::move(f.normal), {h, w, 3});
    if (!f.position.empty()) out["position"] = adopt(std::move(f.position), {h, w, 3});
    if (!f.uv.empty()) out["uv"] = adopt(std::move(f.uv), {h, w, 2});
    if (!f.mesh_id.empty()) out["mesh_id"] = adopt(std::move(f.mesh_id), {h, w});
    if (!f.triangle_id.empty()) out["triangle_id"] = adopt(std::move(f.triangle_id), {h, w});
    py::dict stats;
    stats["ms"] = f.stats.ms;
    stats["triangles_in"] = f.stats.triangles_in;
    stats["triangles_clipped"] = f.stats.triangles_clipped;
    stats["triangles_culled"] = f.stats.triangles_culled;
    stats["triangles_drawn"] = f.stats.triangles_drawn;
    stats["fragments_shaded"] = f.stats.fragments_shaded;
    out["stats"] = stats;
    return out;
}

}  // namespace

PYBIND11_MODULE(rendu, m) {
    m.doc() = "rendu: a CPU renderer that draws what OpenGL draws, with no GPU and no context. load() or Scene([Mesh]) "
              "gives a scene; render() gives its colour and exact buffers as numpy arrays.";
    py::register_exception<rendu::Error>(m, "Error", PyExc_ValueError).doc() =
        "Bad input: the one-line message the rendu command line gives for the same mistake.";
    m.attr("NO_ID") = rendu::kNoId;

    py::class_<rendu::Mesh>(m, "Mesh", "A triangle mesh as arrays, in world coordinates.")
        .def(py::init([](const py::object& positions, const py::object& triangles, const py::object& normals, const py::object& uvs,
                         const py::object& colors) {
                 rendu::Mesh mesh;
                 mesh.positions = float_rows(positions, 3, "positions");
                 mesh.triangles = index_rows(triangles);
                 mesh.normals = float_rows(normals, 3, "normals");
                 mesh.uvs = float_rows(uvs, 2, "uvs");
                 mesh.colors = float_rows(colors, 3, "colors");
                 return mesh;
             }),
             py::arg("positions"), py::arg("triangles"), py::arg("normals") = py::none(), py::arg("uvs") = py::none(),
             py::arg("colors") = py::none(),
             "positions: (N, 3) floats; triangles: (M, 3) integers, counter-clockwise seen from the front; normals: "
             "(N, 3) floats, computed from the faces when None; uvs: (N, 2) floats; colors: (N, 3) linear RGB floats.")
        .def_property_readonly("vertex_count", [](const rendu::Mesh& mesh) { return mesh.positions.size() / 3; })
        .def_property_readonly("triangle_count", [](const rendu::Mesh& mesh) { return mesh.triangles.size() / 3; });

    py::class_<rendu::Scene>(m, "Scene", "What render() draws: a file's content, or meshes. Safe to render from several threads.")
        .def(py::init([](const std::vector<rendu::Mesh>& meshes, bool fit) {
                 py::gil_scoped_release released;  // normals computed for big meshes take a while
                 return rendu::Scene::from_meshes(meshes, fit);
             }),
             py::arg("meshes"), py::arg("fit") = false,
             "A scene of meshes (a list of Mesh). fit: move and scale them to a radius-1 sphere at the origin.")
        .def_property_readonly("width", &rendu::Scene::width, "The scene's own image width, used when render() gives none.")
        .def_property_readonly("height", &rendu::Scene::height)
        .def_property_readonly("mesh_count", &rendu::Scene::mesh_count)
        .def_property_readonly("triangle_count", &rendu::Scene::triangle_count)
        .def_property_readonly("name", &rendu::Scene::name)
        .def_property_readonly("warnings", &rendu::Scene::warnings, "What the loader left out or changed, one line each.")
        .def("__repr__", [](const rendu::Scene& s) {
            return "<rendu.Scene '" + s.name() + "': " + std::to_string(s.mesh_count()) + " meshes, " + std::to_string(s.triangle_count()) + " triangles>";
        });

    m.def("load", &rendu::Scene::load, py::arg("path"), py::arg("fit") = false, py::call_guard<py::gil_scoped_release>(),
          "Loads a scene (.json) or a model file (.obj, .gltf, .glb). fit: move and scale the model to a radius-1 sphere "
          "at the origin, as the command line does for a bare model; by default the file's coordinates stay, for poses "
          "given in them. Raises rendu.Error naming the file.");
    m.def("built_in", &rendu::Scene::built_in, "The built-in scene that the rendu command shows when given no file.");
    m.def("render", &render, py::arg("scene"), py::kw_only(), py::arg("width") = 0, py::arg("height") = 0,
          py::arg("intrinsics") = py::none(), py::arg("pose") = py::none(), py::arg("orbit") = py::none(), py::arg("look_at") = py::none(),
          py::arg("near") = py::none(), py::arg("far") = py::none(), py::arg("shading") = "", py::arg("msaa") = 1,
          py::arg("threads") = 0, py::arg("aovs") = std::vector<std::string>{},
          R"(Renders one frame of `scene` and returns a dict of numpy arrays, row 0 at the top:
  color        (height, width, 3) uint8, RGB
  depth        (height, width) float32: linear view depth, inf where no triangle shows
  normal       (height, width, 3) float32: view-space unit normal (x right, y up, z towards the eye)
  position     (height, width, 3) float32: world position
  uv           (height, width, 2) float32
  mesh_id      (height, width) uint32: the mesh's index, rendu.NO_ID where none
  triangle_id  (height, width) uint32: the triangle's index in its mesh, rendu.NO_ID where none
  stats        dict: ms, triangles_in, triangles_clipped, triangles_culled, triangles_drawn, fragments_shaded
Only color, stats and the buffers named in `aovs` are present.

Arguments (keywords):
  width, height  image size in pixels; 0: the scene's own
  intrinsics     (fx, fy, cx, cy) in pixels, OpenCV's pinhole camera, (0, 0) the centre of the top-left pixel
  pose           4x4 camera-to-world matrix in OpenCV's axes (x right, y down, looking along +z), rigid
  orbit          (azimuth, elevation, distance): degrees, degrees, scene units, around the scene's target
  look_at        (eye, target) or (eye, target, up), each 3 numbers: a camera at eye looking at target, up (0, 1, 0)
                 by default; at most one of orbit, look_at and pose
  near, far      the clip planes' distances
  shading        "unlit", "flat", "gouraud", "phong" or "blinn"; "": the scene's
  msaa           samples per pixel: 1, 2, 4, 8 or 16; ids and depth are then sample 0's, the colour resolved
  threads        0: one per core
  aovs           buffers beside the colour: any of "depth", "normal", "position", "uv", "mesh_id", "triangle_id"
The GIL is released while the frame renders. A bad value raises rendu.Error with the message the command line gives
for it (its option names included: --camera for orbit, --near, --msaa, ...); an array of the wrong shape or type
raises ValueError naming the argument.)");
}
