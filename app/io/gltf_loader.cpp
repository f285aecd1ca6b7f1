// glTF 2.0 through tinygltf (Debian's shared library: this is the only file that includes tiny_gltf.h, and it never
// defines TINYGLTF_IMPLEMENTATION). tinygltf parses JSON, GLB chunks and buffers; everything after that is ours:
// validation first (so reads below need no checks), then the default scene walked into app::Model.
// Images are kept encoded by tinygltf and decoded here with stb, only those used as base colour.
//
// [SECTION] index: helpers / validation / accessor reads / materials and textures / primitives / scene walk
#include "app/io/gltf_loader.h"

#include "app/io/image_io.h"
#include "app/io/model_files.h"
#include "app/scene/error.h"

#include <tiny_gltf.h>
#include <stb_image.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

namespace fs = std::filesystem;

namespace app {

namespace {

// [SECTION] Helpers

constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE, kUnsignedByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
              kShort = TINYGLTF_COMPONENT_TYPE_SHORT, kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
              kUnsignedInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

// Accessors larger than this are refused before anything is allocated (a bufferView-less accessor is all zeros and
// could otherwise ask for any count).
constexpr std::size_t kMaxAccessorElements = std::size_t{1} << 28;

std::size_t component_size(int component_type) {
    switch (component_type) {
        case kByte:
        case kUnsignedByte: return 1;
        case kShort:
        case kUnsignedShort: return 2;
        case kUnsignedInt:
        case kFloat: return 4;
        default: return 0;  // TINYGLTF_COMPONENT_TYPE_INT and DOUBLE are not glTF 2.0 accessor types
    }
}

std::size_t component_count(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4:
        case TINYGLTF_TYPE_MAT2: return 4;
        case TINYGLTF_TYPE_MAT3: return 9;
        case TINYGLTF_TYPE_MAT4: return 16;
        default: return 0;
    }
}

const char* type_name(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return "SCALAR";
        case TINYGLTF_TYPE_VEC2: return "VEC2";
        case TINYGLTF_TYPE_VEC3: return "VEC3";
        case TINYGLTF_TYPE_VEC4: return "VEC4";
        case TINYGLTF_TYPE_MAT2: return "MAT2";
        case TINYGLTF_TYPE_MAT3: return "MAT3";
        case TINYGLTF_TYPE_MAT4: return "MAT4";
        default: return "?";
    }
}

const char* component_name(int component_type) {
    switch (component_type) {
        case kByte: return "byte";
        case kUnsignedByte: return "unsigned byte";
        case kShort: return "short";
        case kUnsignedShort: return "unsigned short";
        case kUnsignedInt: return "unsigned int";
        case kFloat: return "float";
        default: return "?";
    }
}

// Bytes of one element. Matrix columns of 1- and 2-byte components are padded to 4 bytes (glTF 2.0 §3.6.2.4).
std::size_t element_size(int component_type, int type) {
    const std::size_t size = component_size(component_type);
    const std::size_t columns = type == TINYGLTF_TYPE_MAT2 ? 2 : type == TINYGLTF_TYPE_MAT3 ? 3 : type == TINYGLTF_TYPE_MAT4 ? 4 : 0;
    if (columns == 0) return size * component_count(type);
    const std::size_t column_bytes = (size * columns + 3) / 4 * 4;
    return column_bytes * columns;
}

// Component -> float: normalized integers map to [0, 1] or [-1, 1] (glTF 2.0 §3.11), others convert by value.
float read_component(const unsigned char* p, int component_type, bool normalized) {
    switch (component_type) {
        case kByte: {
            std::int8_t v;
            std::memcpy(&v, p, 1);
            return normalized ? std::max(static_cast<float>(v) / 127.0f, -1.0f) : static_cast<float>(v);
        }
        case kUnsignedByte: return normalized ? static_cast<float>(*p) / 255.0f : static_cast<float>(*p);
        case kShort: {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? std::max(static_cast<float>(v) / 32767.0f, -1.0f) : static_cast<float>(v);
        }
        case kUnsignedShort: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? static_cast<float>(v) / 65535.0f : static_cast<float>(v);
        }
        case kUnsignedInt: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return normalized ? static_cast<float>(static_cast<double>(v) / 4294967295.0) : static_cast<float>(v);
        }
        default: {
            float v;
            std::memcpy(&v, p, 4);
            return v;
        }
    }
}

std::uint32_t read_unsigned(const unsigned char* p, int component_type) {
    switch (component_type) {
        case kUnsignedByte: return *p;
        case kUnsignedShort: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return v;
        }
        default: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
    }
}

// tinygltf's messages end in newlines and sometimes hold several; ours are one line.
std::string one_line(const std::string& text) {
    std::string out;
    bool pending_separator = false;
    for (char c : text) {
        if (c == '\n' || c == '\r') {
            pending_separator = !out.empty();
            continue;
        }
        if (pending_separator) out += "; ";
        pending_separator = false;
        out += static_cast<unsigned char>(c) < 0x20 ? ' ' : c;
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (!one_line(line).empty()) lines.push_back(one_line(line));
    return lines;
}

// The largest file rendu reads, the glTF itself or a buffer or image it names: tinygltf counts bytes in 32 bits.
constexpr std::uintmax_t kMaxFileBytes = std::numeric_limits<unsigned int>::max();

// File callback for the buffers and images a glTF names: tinygltf's own reads the whole file whatever its size (a
// 4 GiB buffer took 82 s and 4 GiB of memory to read). This one asks the size first and reads in one call.
bool read_named_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec) {
        *err = ec.message();
        return false;
    }
    if (size > kMaxFileBytes) {
        *err = "larger than the 4 GiB rendu reads";
        return false;
    }
    std::ifstream file(path, std::ios::binary);
    out->resize(static_cast<std::size_t>(size));
    if (!file || !file.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size))) {
        *err = std::string("cannot read: ") + std::strerror(errno);
        return false;
    }
    return true;
}

// The files tinygltf looks up, held to the rule for a model's files (model_files.h). tinygltf joins each URI to the
// folder it is given (here the model's own, absolute) and then to ".", the working folder; only the first is
// answered, and a URI the rule refuses is kept to be reported as it is.
struct ModelFileLookup {
    std::string prefix;  // the model's folder and a separator, as tinygltf joins it to a URI
    std::string refused_uri, refusal;

    static bool exists(const std::string& joined, void* self) {
        auto& lookup = *static_cast<ModelFileLookup*>(self);
        if (joined.rfind(lookup.prefix, 0) != 0) return false;  // the working folder: never looked in
        const std::string uri = joined.substr(lookup.prefix.size());
        if (const std::optional<std::string> why = model_file_refusal(uri)) {
            if (lookup.refused_uri.empty()) lookup.refused_uri = uri, lookup.refusal = *why;
            return false;
        }
        std::error_code ec;
        return fs::is_regular_file(joined, ec);
    }
    // No ~ or $VARIABLE expansion (tinygltf's own runs wordexp on the path).
    static std::string as_is(const std::string& path, void*) { return path; }
};

// Image callback: keep the encoded bytes, decode later only what a material uses. A bufferView image is read later
// from the validated view, because tinygltf hands over a pointer it has not range-checked.
bool keep_encoded_image(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void*) {
    image->as_is = true;
    if (image->bufferView < 0 && bytes != nullptr && size > 0) image->image.assign(bytes, bytes + size);
    return true;
}

bool all_finite(const std::vector<double>& values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// [SECTION] The reader

class GltfReader {
public:
    GltfReader(const fs::path& path, const LoadOptions& options) : path_(path), name_(path.string()), options_(options) {
        model_.source = name_;
    }

    Model load() {
        parse();
        check_version_and_extensions();
        validate();
        convert_materials();
        walk_scene();
        if (model_.meshes.empty()) {
            if (primitives_without_position_ > 0 && primitives_dropped_non_finite_ == 0)
                fail("nothing to draw: no primitive has a POSITION attribute");
            if (primitives_dropped_non_finite_ > 0) fail("nothing to draw: every primitive lost all its geometry to NaN or infinite positions");
            fail("nothing to draw: the scene has no mesh");
        }
        return std::move(model_);
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throw InputError(name_ + ": " + what); }
    void warn(const std::string& what) { model_.warnings.push_back(name_ + ": " + what); }

    static std::string prim_name(std::size_t mesh, std::size_t primitive) {
        return "mesh " + std::to_string(mesh) + " primitive " + std::to_string(primitive);
    }

    void parse() {
        std::error_code ec;
        if (fs::is_directory(path_, ec)) fail("is a directory, not a file");
        std::ifstream file(path_, std::ios::binary);
        if (!file) fail(std::string("cannot open: ") + std::strerror(errno));
        if (const std::uintmax_t size = fs::file_size(path_, ec); !ec && size > kMaxFileBytes) fail("file larger than 4 GiB");
        std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
        if (bytes.empty()) fail("empty file");
        if (bytes.size() > kMaxFileBytes) fail("file larger than 4 GiB");  // a file that grew, or no size to ask
        std::string extension = path_.extension().string();
        std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        const bool binary = extension == ".glb" || (bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0);

        tinygltf::TinyGLTF loader;
        loader.SetImageLoader(keep_encoded_image, nullptr);
        const std::string base_dir = model_folder(path_).string();
        ModelFileLookup lookup{base_dir.empty() || base_dir.back() == '/' ? base_dir : base_dir + "/", {}, {}};
        loader.SetFsCallbacks({&ModelFileLookup::exists, &ModelFileLookup::as_is, &read_named_file, &tinygltf::WriteWholeFile, &lookup});
        std::string err, warnings;
        bool ok = false;
        try {
            ok = binary ? loader.LoadBinaryFromMemory(&gltf_, &err, &warnings, bytes.data(), static_cast<unsigned int>(bytes.size()), base_dir)
                        : loader.LoadASCIIFromString(&gltf_, &err, &warnings, reinterpret_cast<const char*>(bytes.data()),
                                                     static_cast<unsigned int>(bytes.size()), base_dir);
        } catch (const std::exception& e) {
            fail(one_line(e.what()));
        }
        if (!lookup.refused_uri.empty()) fail("URI '" + lookup.refused_uri + "' " + lookup.refusal);
        if (!ok) fail(err.empty() ? std::string("tinygltf could not read it") : one_line(err));
        for (const std::string& line : lines_of(warnings)) warn(line);
    }

    void check_version_and_extensions() {
        const std::string& version = gltf_.asset.version;
        const auto major_of = [](const std::string& v) { return v.empty() ? -1 : std::atoi(v.c_str()); };
        if (version.empty()) fail("asset.version is missing");
        if (major_of(version) != 2) fail("unsupported glTF version " + version + " (rendu reads 2.x)");
        if (!gltf_.asset.minVersion.empty() && gltf_.asset.minVersion != "2.0")
            fail("asset.minVersion " + gltf_.asset.minVersion + " is newer than the glTF 2.0 rendu reads");
        static const std::set<std::string> supported = {"KHR_texture_transform", "KHR_lights_punctual", "KHR_materials_unlit",
                                                        "KHR_mesh_quantization"};
        for (const std::string& ext : gltf_.extensionsRequired)
            if (!supported.count(ext)) fail("requires extension " + ext + ", which rendu does not support");
    }

    // [SECTION] Validation: every index and byte range, before any read.

    void validate() {
        const std::size_t buffer_count = gltf_.buffers.size(), view_count = gltf_.bufferViews.size();
        for (std::size_t i = 0; i < view_count; ++i) {
            const tinygltf::BufferView& view = gltf_.bufferViews[i];
            const std::string what = "bufferView " + std::to_string(i) + ": ";
            if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= buffer_count)
                fail(what + "buffer " + std::to_string(view.buffer) + " does not exist (" + std::to_string(buffer_count) + " buffers)");
            const std::size_t size = gltf_.buffers[static_cast<std::size_t>(view.buffer)].data.size();
            if (view.byteLength == 0) fail(what + "byteLength is 0");
            if (view.byteOffset > size || view.byteLength > size - view.byteOffset)
                fail(what + "bytes " + std::to_string(view.byteOffset) + ".." + std::to_string(view.byteOffset + view.byteLength) +
                     " run past the end of buffer " + std::to_string(view.buffer) + " (" + std::to_string(size) + " bytes)");
            if (view.byteStride != 0 && (view.byteStride < 4 || view.byteStride > 252 || view.byteStride % 4 != 0))
                fail(what + "byteStride " + std::to_string(view.byteStride) + " is not a multiple of 4 in 4..252");
        }
        for (std::size_t i = 0; i < gltf_.accessors.size(); ++i) validate_accessor(i);
        validate_meshes();
        validate_textures_and_materials();
        validate_nodes_and_scenes();
    }

    const tinygltf::BufferView* view_of(int index) const {
        return index >= 0 && static_cast<std::size_t>(index) < gltf_.bufferViews.size() ? &gltf_.bufferViews[static_cast<std::size_t>(index)]
                                                                                        : nullptr;
    }

    void validate_accessor(std::size_t i) {
        const tinygltf::Accessor& a = gltf_.accessors[i];
        const std::string what = "accessor " + std::to_string(i) + ": ";
        if (component_size(a.componentType) == 0)
            fail(what + "componentType " + std::to_string(a.componentType) + " is not a glTF 2.0 component type");
        if (component_count(a.type) == 0) fail(what + "unknown type");
        if (a.count == 0) fail(what + "count is 0");
        if (a.count > kMaxAccessorElements) fail(what + "count " + std::to_string(a.count) + " is larger than rendu accepts");
        const std::size_t element = element_size(a.componentType, a.type);
        const std::string layout = std::to_string(a.count) + " x " + type_name(a.type) + " " + component_name(a.componentType);
        if (a.bufferView >= 0) {
            const tinygltf::BufferView* view = view_of(a.bufferView);
            if (!view)
                fail(what + "bufferView " + std::to_string(a.bufferView) + " does not exist (" + std::to_string(gltf_.bufferViews.size()) + " bufferViews)");
            const std::size_t stride = view->byteStride != 0 ? view->byteStride : element;
            if (stride < element) fail(what + "byteStride " + std::to_string(stride) + " is smaller than one element (" + std::to_string(element) + " bytes)");
            // offset + stride * (count - 1) + element <= byteLength, without overflow.
            const std::size_t length = view->byteLength;
            const bool fits = a.byteOffset <= length && element <= length - a.byteOffset &&
                              (a.count - 1) <= (length - a.byteOffset - element) / stride;
            if (!fits)
                fail(what + layout + " at byteOffset " + std::to_string(a.byteOffset) + " (stride " + std::to_string(stride) +
                     ") run past the end of bufferView " + std::to_string(a.bufferView) + " (" + std::to_string(length) + " bytes)");
        } else if (a.bufferView != -1) {
            fail(what + "bufferView " + std::to_string(a.bufferView) + " does not exist");
        }
        if (!a.sparse.isSparse) return;
        const auto& sparse = a.sparse;
        if (sparse.count < 1 || static_cast<std::size_t>(sparse.count) > a.count)
            fail(what + "sparse count " + std::to_string(sparse.count) + " outside 1.." + std::to_string(a.count));
        const auto count = static_cast<std::size_t>(sparse.count);
        const std::size_t index_size = component_size(sparse.indices.componentType);
        if (sparse.indices.componentType != kUnsignedByte && sparse.indices.componentType != kUnsignedShort &&
            sparse.indices.componentType != kUnsignedInt)
            fail(what + "sparse indices must be unsigned byte, short or int");
        const auto check_range = [&](int view_index, int offset, std::size_t bytes, const char* part) {
            const tinygltf::BufferView* view = view_of(view_index);
            if (!view) fail(what + "sparse " + part + " bufferView " + std::to_string(view_index) + " does not exist");
            if (offset < 0 || static_cast<std::size_t>(offset) > view->byteLength || bytes > view->byteLength - static_cast<std::size_t>(offset))
                fail(what + "sparse " + part + " (" + std::to_string(bytes) + " bytes at byteOffset " + std::to_string(offset) +
                     ") run past the end of bufferView " + std::to_string(view_index) + " (" + std::to_string(view->byteLength) + " bytes)");
        };
        check_range(sparse.indices.bufferView, sparse.indices.byteOffset, count * index_size, "indices");
        check_range(sparse.values.bufferView, sparse.values.byteOffset, count * element, "values");
    }

    void check_accessor_index(int index, const std::string& what) const {
        if (index < 0 || static_cast<std::size_t>(index) >= gltf_.accessors.size())
            fail(what + " refers to accessor " + std::to_string(index) + ", but the file has " + std::to_string(gltf_.accessors.size()) +
                 " accessors");
    }

    void validate_meshes() {
        for (std::size_t m = 0; m < gltf_.meshes.size(); ++m)
            for (std::size_t p = 0; p < gltf_.meshes[m].primitives.size(); ++p) {
                const tinygltf::Primitive& prim = gltf_.meshes[m].primitives[p];
                const std::string what = prim_name(m, p);
                if (prim.mode < TINYGLTF_MODE_POINTS || prim.mode > TINYGLTF_MODE_TRIANGLE_FAN)
                    fail(what + ": mode " + std::to_string(prim.mode) + " is not a glTF primitive mode");
                if (prim.material < -1 || prim.material >= static_cast<int>(gltf_.materials.size()))
                    fail(what + ": material " + std::to_string(prim.material) + " does not exist (" + std::to_string(gltf_.materials.size()) + " materials)");
                std::optional<std::size_t> vertex_count;
                const auto position = prim.attributes.find("POSITION");
                if (position != prim.attributes.end()) {
                    check_accessor_index(position->second, what + ": attribute POSITION");
                    vertex_count = gltf_.accessors[static_cast<std::size_t>(position->second)].count;
                }
                for (const auto& [attribute, index] : prim.attributes) {
                    check_accessor_index(index, what + ": attribute " + attribute);
                    const tinygltf::Accessor& a = gltf_.accessors[static_cast<std::size_t>(index)];
                    if (vertex_count && a.count != *vertex_count)
                        fail(what + ": attribute " + attribute + " has " + std::to_string(a.count) + " elements, POSITION has " +
                             std::to_string(*vertex_count));
                    check_attribute_type(attribute, a, index, what);
                }
                if (prim.indices != -1) {
                    check_accessor_index(prim.indices, what + ": indices");
                    const tinygltf::Accessor& a = gltf_.accessors[static_cast<std::size_t>(prim.indices)];
                    if (a.type != TINYGLTF_TYPE_SCALAR ||
                        (a.componentType != kUnsignedByte && a.componentType != kUnsignedShort && a.componentType != kUnsignedInt))
                        fail("accessor " + std::to_string(prim.indices) + ": indices of " + what + " must be SCALAR unsigned byte, short or int, not " +
                             type_name(a.type) + " " + component_name(a.componentType));
                }
            }
    }

    void check_attribute_type(const std::string& attribute, const tinygltf::Accessor& a, int index, const std::string& what) const {
        const auto expect = [&](bool ok, const char* needed) {
            if (!ok)
                fail("accessor " + std::to_string(index) + ": " + attribute + " of " + what + " must be " + needed + ", not " +
                     type_name(a.type) + " " + component_name(a.componentType));
        };
        const bool normalized_small = a.normalized && (a.componentType == kUnsignedByte || a.componentType == kUnsignedShort);
        if (attribute == "POSITION") expect(a.type == TINYGLTF_TYPE_VEC3, "VEC3");
        else if (attribute == "NORMAL") expect(a.type == TINYGLTF_TYPE_VEC3, "VEC3");
        else if (attribute.rfind("TEXCOORD_", 0) == 0) expect(a.type == TINYGLTF_TYPE_VEC2, "VEC2");
        else if (attribute.rfind("COLOR_", 0) == 0)
            expect((a.type == TINYGLTF_TYPE_VEC3 || a.type == TINYGLTF_TYPE_VEC4) && (a.componentType == kFloat || normalized_small),
                   "VEC3 or VEC4 of float or normalized unsigned byte/short");
    }

    void validate_textures_and_materials() {
        const auto count = [](const auto& v) { return static_cast<int>(v.size()); };
        for (std::size_t i = 0; i < gltf_.images.size(); ++i) {
            const int view = gltf_.images[i].bufferView;
            if (view != -1 && !view_of(view)) fail("image " + std::to_string(i) + ": bufferView " + std::to_string(view) + " does not exist");
        }
        for (std::size_t i = 0; i < gltf_.textures.size(); ++i) {
            const tinygltf::Texture& t = gltf_.textures[i];
            if (t.source < -1 || t.source >= count(gltf_.images))
                fail("texture " + std::to_string(i) + ": image " + std::to_string(t.source) + " does not exist (" + std::to_string(gltf_.images.size()) + " images)");
            if (t.sampler < -1 || t.sampler >= count(gltf_.samplers))
                fail("texture " + std::to_string(i) + ": sampler " + std::to_string(t.sampler) + " does not exist");
        }
        for (std::size_t i = 0; i < gltf_.materials.size(); ++i) {
            const tinygltf::Material& m = gltf_.materials[i];
            const int texture = m.pbrMetallicRoughness.baseColorTexture.index;
            if (texture < -1 || texture >= count(gltf_.textures))
                fail("material " + std::to_string(i) + ": baseColorTexture " + std::to_string(texture) + " does not exist (" +
                     std::to_string(gltf_.textures.size()) + " textures)");
            if (!all_finite(m.pbrMetallicRoughness.baseColorFactor)) fail("material " + std::to_string(i) + ": baseColorFactor is not finite");
        }
    }

    static int light_of(const tinygltf::Node& node) {
        const auto it = node.extensions.find("KHR_lights_punctual");
        if (it == node.extensions.end() || !it->second.IsObject() || !it->second.Has("light")) return -1;
        const tinygltf::Value& light = it->second.Get("light");
        return light.IsNumber() ? light.GetNumberAsInt() : -2;
    }

    void validate_nodes_and_scenes() {
        const int node_count = static_cast<int>(gltf_.nodes.size());
        for (int i = 0; i < node_count; ++i) {
            const tinygltf::Node& n = gltf_.nodes[static_cast<std::size_t>(i)];
            const std::string what = "node " + std::to_string(i) + ": ";
            if (n.mesh < -1 || n.mesh >= static_cast<int>(gltf_.meshes.size())) fail(what + "mesh " + std::to_string(n.mesh) + " does not exist");
            if (n.camera < -1 || n.camera >= static_cast<int>(gltf_.cameras.size())) fail(what + "camera " + std::to_string(n.camera) + " does not exist");
            const int light = light_of(n);
            if (light < -1 || light >= static_cast<int>(gltf_.lights.size())) fail(what + "KHR_lights_punctual light " + std::to_string(light) + " does not exist");
            for (int child : n.children)
                if (child < 0 || child >= node_count) fail(what + "child " + std::to_string(child) + " does not exist (" + std::to_string(node_count) + " nodes)");
            const auto check_size = [&](const std::vector<double>& v, std::size_t size, const char* field) {
                if (!v.empty() && v.size() != size) fail(what + field + " has " + std::to_string(v.size()) + " values, not " + std::to_string(size));
                if (!all_finite(v)) fail(what + field + " is not finite");
            };
            check_size(n.matrix, 16, "matrix");
            check_size(n.translation, 3, "translation");
            check_size(n.rotation, 4, "rotation");
            check_size(n.scale, 3, "scale");
        }
        // Iterative depth-first search with three colours: reaching a grey node again means a cycle.
        enum : std::uint8_t { kWhite, kGrey, kBlack };
        std::vector<std::uint8_t> colour(static_cast<std::size_t>(node_count), kWhite);
        for (int root = 0; root < node_count; ++root) {
            if (colour[static_cast<std::size_t>(root)] != kWhite) continue;
            std::vector<std::pair<int, std::size_t>> stack{{root, 0}};
            colour[static_cast<std::size_t>(root)] = kGrey;
            while (!stack.empty()) {
                auto& [node, next_child] = stack.back();
                const auto& children = gltf_.nodes[static_cast<std::size_t>(node)].children;
                if (next_child == children.size()) {
                    colour[static_cast<std::size_t>(node)] = kBlack;
                    stack.pop_back();
                    continue;
                }
                const int child = children[next_child++];
                if (colour[static_cast<std::size_t>(child)] == kGrey)
                    fail("node " + std::to_string(node) + ": node graph has a cycle (child " + std::to_string(child) + " is its own ancestor)");
                if (colour[static_cast<std::size_t>(child)] == kWhite) {
                    colour[static_cast<std::size_t>(child)] = kGrey;
                    stack.push_back({child, 0});
                }
            }
        }
        for (std::size_t s = 0; s < gltf_.scenes.size(); ++s)
            for (int node : gltf_.scenes[s].nodes)
                if (node < 0 || node >= node_count) fail("scene " + std::to_string(s) + ": node " + std::to_string(node) + " does not exist");
        if (gltf_.defaultScene < -1 || gltf_.defaultScene >= static_cast<int>(gltf_.scenes.size()))
            fail("default scene " + std::to_string(gltf_.defaultScene) + " does not exist");
    }

    // [SECTION] Accessor reads (all ranges were validated above)

    template <class T, class Read>
    std::vector<T> read_accessor(int index, Read&& read) const {
        const tinygltf::Accessor& a = gltf_.accessors[static_cast<std::size_t>(index)];
        const std::size_t components = component_count(a.type), csize = component_size(a.componentType);
        const std::size_t element = element_size(a.componentType, a.type);
        std::vector<T> out(a.count * components, T{});
        if (a.bufferView >= 0) {
            const tinygltf::BufferView& view = gltf_.bufferViews[static_cast<std::size_t>(a.bufferView)];
            const std::size_t stride = view.byteStride != 0 ? view.byteStride : element;
            const unsigned char* base = gltf_.buffers[static_cast<std::size_t>(view.buffer)].data.data() + view.byteOffset + a.byteOffset;
            for (std::size_t e = 0; e < a.count; ++e)
                for (std::size_t c = 0; c < components; ++c) out[e * components + c] = read(base + e * stride + c * csize, a);
        }
        if (a.sparse.isSparse) {
            const auto& sparse = a.sparse;
            const tinygltf::BufferView& iview = gltf_.bufferViews[static_cast<std::size_t>(sparse.indices.bufferView)];
            const tinygltf::BufferView& vview = gltf_.bufferViews[static_cast<std::size_t>(sparse.values.bufferView)];
            const unsigned char* indices = gltf_.buffers[static_cast<std::size_t>(iview.buffer)].data.data() + iview.byteOffset +
                                           static_cast<std::size_t>(sparse.indices.byteOffset);
            const unsigned char* values = gltf_.buffers[static_cast<std::size_t>(vview.buffer)].data.data() + vview.byteOffset +
                                          static_cast<std::size_t>(sparse.values.byteOffset);
            const std::size_t isize = component_size(sparse.indices.componentType);
            std::uint32_t previous = 0;
            for (std::size_t s = 0; s < static_cast<std::size_t>(sparse.count); ++s) {
                const std::uint32_t target = read_unsigned(indices + s * isize, sparse.indices.componentType);
                if (target >= a.count)
                    fail("accessor " + std::to_string(index) + ": sparse index " + std::to_string(target) + " is not below count " + std::to_string(a.count));
                if (s > 0 && target <= previous)
                    fail("accessor " + std::to_string(index) + ": sparse indices are not strictly increasing (" + std::to_string(previous) +
                         " then " + std::to_string(target) + ")");
                previous = target;
                for (std::size_t c = 0; c < components; ++c)
                    out[target * components + c] = read(values + s * element + c * csize, a);
            }
        }
        return out;
    }

    std::vector<float> read_floats(int index) const {
        return read_accessor<float>(index, [](const unsigned char* p, const tinygltf::Accessor& a) {
            return read_component(p, a.componentType, a.normalized);
        });
    }

    std::vector<std::uint32_t> read_indices(int index) const {
        return read_accessor<std::uint32_t>(index, [](const unsigned char* p, const tinygltf::Accessor& a) {
            return read_unsigned(p, a.componentType);
        });
    }

    // [SECTION] Materials and textures

    static Wrap wrap_of(int mode) {
        switch (mode) {
            case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return Wrap::MirroredRepeat;
            case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return Wrap::ClampToEdge;
            default: return Wrap::Repeat;
        }
    }

    // rendu has three filters; glTF's six min/mag combinations map to the closest one. No sampler or no minFilter
    // lets the implementation choose: trilinear, as GPU viewers do.
    static Filter filter_of(int min_filter, int mag_filter) {
        if (min_filter == TINYGLTF_TEXTURE_FILTER_NEAREST || (min_filter == -1 && mag_filter == TINYGLTF_TEXTURE_FILTER_NEAREST))
            return mag_filter == TINYGLTF_TEXTURE_FILTER_LINEAR ? Filter::Bilinear : Filter::Nearest;
        if (min_filter == TINYGLTF_TEXTURE_FILTER_LINEAR) return Filter::Bilinear;
        return Filter::Trilinear;
    }

    // KHR_texture_transform is defined on glTF's uv (v down); Mesh::uvs are flipped, F(u, v) = (u, 1 - v). The same
    // mapping in rendu's space is F o T o F: scale unchanged, glTF's rotation matrix [c s; -s c] becomes the
    // counter-clockwise [c -s; s c] of the same angle, and the offset becomes F(offset + R S (0, 1)).
    static void apply_texture_transform(const tinygltf::ExtensionMap& extensions, Material& m) {
        const auto it = extensions.find("KHR_texture_transform");
        if (it == extensions.end() || !it->second.IsObject()) return;
        const tinygltf::Value& t = it->second;
        const auto pair = [&](const char* key, glm::vec2 fallback) {
            if (!t.Has(key)) return fallback;
            const tinygltf::Value& v = t.Get(key);
            if (!v.IsArray() || v.ArrayLen() != 2 || !v.Get(0).IsNumber() || !v.Get(1).IsNumber()) return fallback;
            return glm::vec2(static_cast<float>(v.Get(0).GetNumberAsDouble()), static_cast<float>(v.Get(1).GetNumberAsDouble()));
        };
        const glm::vec2 offset = pair("offset", glm::vec2(0.0f)), scale = pair("scale", glm::vec2(1.0f));
        const float rotation = t.Has("rotation") && t.Get("rotation").IsNumber() ? static_cast<float>(t.Get("rotation").GetNumberAsDouble()) : 0.0f;
        if (t.Has("texCoord") && t.Get("texCoord").IsNumber()) m.texcoord_set = t.Get("texCoord").GetNumberAsInt();
        m.uv_scale = scale;
        m.uv_rotation = rotation;
        m.uv_offset = {offset.x + scale.y * std::sin(rotation), 1.0f - offset.y - scale.y * std::cos(rotation)};
    }

    void convert_materials() {
        for (std::size_t i = 0; i < gltf_.materials.size(); ++i) {
            const tinygltf::Material& g = gltf_.materials[i];
            Material m;
            m.name = g.name.empty() ? "material " + std::to_string(i) : g.name;
            const std::vector<double>& factor = g.pbrMetallicRoughness.baseColorFactor;
            if (factor.size() >= 3) m.base_color = {static_cast<float>(factor[0]), static_cast<float>(factor[1]), static_cast<float>(factor[2])};
            if (factor.size() >= 4) m.opacity = static_cast<float>(factor[3]);
            m.double_sided = g.doubleSided;
            const tinygltf::TextureInfo& info = g.pbrMetallicRoughness.baseColorTexture;
            m.texcoord_set = info.texCoord;
            if (info.index >= 0) {
                const tinygltf::Texture& texture = gltf_.textures[static_cast<std::size_t>(info.index)];
                if (texture.sampler >= 0) {
                    const tinygltf::Sampler& s = gltf_.samplers[static_cast<std::size_t>(texture.sampler)];
                    m.wrap_s = wrap_of(s.wrapS);
                    m.wrap_t = wrap_of(s.wrapT);
                    m.filter = filter_of(s.minFilter, s.magFilter);
                } else {
                    m.filter = Filter::Trilinear;
                }
                apply_texture_transform(info.extensions, m);
                if (options_.textures && texture.source >= 0) m.base_color_texture = texture_for_image(texture.source);
                else if (texture.source < 0) warn("texture " + std::to_string(info.index) + " has no image; material " + std::to_string(i) + " goes untextured");
            }
            model_.materials.push_back(std::move(m));
        }
    }

    int texture_for_image(int image_index) {
        if (const auto it = texture_of_image_.find(image_index); it != texture_of_image_.end()) return it->second;
        const tinygltf::Image& image = gltf_.images[static_cast<std::size_t>(image_index)];
        TextureImage texture;
        const bool external = !image.uri.empty() && image.uri.rfind("data:", 0) != 0;
        texture.source = external ? (path_.parent_path() / image.uri).string() : name_ + "#image" + std::to_string(image_index);
        const unsigned char* bytes = image.image.data();
        std::size_t size = image.image.size();
        if (image.bufferView >= 0) {
            const tinygltf::BufferView& view = gltf_.bufferViews[static_cast<std::size_t>(image.bufferView)];
            bytes = gltf_.buffers[static_cast<std::size_t>(view.buffer)].data.data() + view.byteOffset;
            size = view.byteLength;
        }
        const std::string what = "image " + std::to_string(image_index) + " (" + texture.source + "): ";
        int width = 0, height = 0, channels = 0;
        stbi_uc* pixels = nullptr;
        if (size == 0) warn(what + "no data (file missing?); showing a checker instead");
        else if (size > static_cast<std::size_t>(std::numeric_limits<int>::max())) warn(what + "too large; showing a checker instead");
        else {
            try {
                check_declared_size({reinterpret_cast<const char*>(bytes), size}, texture.source);
                pixels = stbi_load_from_memory(bytes, static_cast<int>(size), &width, &height, &channels, 4);
                if (!pixels) warn(what + "cannot decode: " + stbi_failure_reason() + "; showing a checker instead");
            } catch (const InputError& e) {
                warn(what + e.what() + "; showing a checker instead");
            }
        }
        if (pixels) {
            texture.texels.resize(width, height);
            std::memcpy(texture.texels.data(), pixels, static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
            stbi_image_free(pixels);
        } else {
            texture.texels = missing_texture_image();
        }
        model_.textures.push_back(std::move(texture));
        const int index = static_cast<int>(model_.textures.size() - 1);
        texture_of_image_[image_index] = index;
        return index;
    }

    // [SECTION] Primitives

    std::optional<Mesh> build_primitive(std::size_t mesh_index, std::size_t prim_index) {
        const tinygltf::Mesh& gmesh = gltf_.meshes[mesh_index];
        const tinygltf::Primitive& prim = gmesh.primitives[prim_index];
        const std::string what = prim_name(mesh_index, prim_index);
        const auto attribute = [&](const std::string& key) {
            const auto it = prim.attributes.find(key);
            return it == prim.attributes.end() ? -1 : it->second;
        };
        const int position = attribute("POSITION");
        if (position < 0) {
            ++primitives_without_position_;
            warn(what + ": no POSITION attribute; skipped");
            return std::nullopt;
        }
        Mesh mesh;
        mesh.name = gmesh.name.empty() ? "mesh " + std::to_string(mesh_index) : gmesh.name;
        if (gmesh.primitives.size() > 1) mesh.name += " #" + std::to_string(prim_index);
        mesh.material = prim.material;

        const std::vector<float> p = read_floats(position);
        const std::size_t vertex_count = p.size() / 3;
        mesh.positions.resize(vertex_count);
        std::vector<bool> finite(vertex_count);
        std::size_t non_finite = 0;
        for (std::size_t i = 0; i < vertex_count; ++i) {
            mesh.positions[i] = {p[3 * i], p[3 * i + 1], p[3 * i + 2]};
            finite[i] = std::isfinite(p[3 * i]) && std::isfinite(p[3 * i + 1]) && std::isfinite(p[3 * i + 2]);
            if (!finite[i]) ++non_finite;
        }

        if (const int normal = attribute("NORMAL"); normal >= 0 && options_.normals) {
            const std::vector<float> n = read_floats(normal);
            mesh.normals.resize(vertex_count);
            std::size_t bad = 0;
            for (std::size_t i = 0; i < vertex_count; ++i) {
                const glm::vec3 v(n[3 * i], n[3 * i + 1], n[3 * i + 2]);
                const float len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
                if (len > 0.0f && std::isfinite(len)) mesh.normals[i] = v / len;
                else ++bad;
            }
            if (bad > 0) {
                warn(what + ": " + std::to_string(bad) + " zero or non-finite normals; the primitive's normals are dropped (compute them)");
                mesh.normals.clear();
            }
        }
        const int set = prim.material >= 0 ? model_.materials[static_cast<std::size_t>(prim.material)].texcoord_set : 0;
        if (const int uv = attribute("TEXCOORD_" + std::to_string(set)); uv >= 0 && options_.uvs) {
            const std::vector<float> t = read_floats(uv);
            mesh.uvs.resize(vertex_count);
            // glTF puts (0, 0) at the top-left of the image; rendu at the bottom-left.
            for (std::size_t i = 0; i < vertex_count; ++i) mesh.uvs[i] = {t[2 * i], 1.0f - t[2 * i + 1]};
        } else if (uv < 0 && prim.material >= 0 && model_.materials[static_cast<std::size_t>(prim.material)].base_color_texture >= 0) {
            warn(what + ": its material samples TEXCOORD_" + std::to_string(set) + ", which the primitive does not have");
        }
        if (const int color = attribute("COLOR_0"); color >= 0 && options_.colors) {
            const std::vector<float> c = read_floats(color);
            const std::size_t stride = c.size() / vertex_count;  // 3 or 4; alpha is not used
            mesh.colors.resize(vertex_count);
            for (std::size_t i = 0; i < vertex_count; ++i) mesh.colors[i] = {c[stride * i], c[stride * i + 1], c[stride * i + 2]};
        }

        std::vector<std::uint32_t> indices;
        if (prim.indices >= 0) {
            indices = read_indices(prim.indices);
            for (std::size_t i = 0; i < indices.size(); ++i)
                if (indices[i] >= vertex_count)
                    fail("accessor " + std::to_string(prim.indices) + ": index " + std::to_string(indices[i]) + " at element " + std::to_string(i) +
                         " is not below the vertex count " + std::to_string(vertex_count) + " (" + what + ")");
        } else {
            indices.resize(vertex_count);
            for (std::size_t i = 0; i < vertex_count; ++i) indices[i] = static_cast<std::uint32_t>(i);
        }
        assemble(mesh, prim.mode, indices, finite, what);
        if (non_finite > 0) {
            warn(what + ": " + std::to_string(non_finite) + " vertices with NaN or infinite positions; the primitives using them are dropped");
            if (mesh.triangles.empty() && mesh.lines.empty() && mesh.points.empty()) {
                ++primitives_dropped_non_finite_;
                return std::nullopt;
            }
        }
        if (mesh.triangles.empty() && mesh.lines.empty() && mesh.points.empty()) {
            warn(what + ": no complete primitive (" + std::to_string(indices.size()) + " indices); skipped");
            return std::nullopt;
        }
        return mesh;
    }

    // Primitive topology -> triangles / lines / points (glTF 2.0 §3.7.2.1 orders for strips and fans).
    void assemble(Mesh& mesh, int mode, const std::vector<std::uint32_t>& idx, const std::vector<bool>& finite, const std::string& what) {
        const std::size_t n = idx.size();
        const auto ok = [&](std::uint32_t i) { return static_cast<bool>(finite[i]); };
        const auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
            if (ok(a) && ok(b) && ok(c)) mesh.triangles.push_back({a, b, c});
        };
        const auto line = [&](std::uint32_t a, std::uint32_t b) {
            if (ok(a) && ok(b)) mesh.lines.push_back({a, b});
        };
        switch (mode) {
            case TINYGLTF_MODE_POINTS:
                for (std::uint32_t i : idx)
                    if (ok(i)) mesh.points.push_back(i);
                break;
            case TINYGLTF_MODE_LINE:
                if (n % 2 != 0) warn(what + ": LINES with an odd index count " + std::to_string(n) + "; the last index is ignored");
                for (std::size_t i = 0; i + 1 < n; i += 2) line(idx[i], idx[i + 1]);
                break;
            case TINYGLTF_MODE_LINE_STRIP:
            case TINYGLTF_MODE_LINE_LOOP:
                for (std::size_t i = 0; i + 1 < n; ++i) line(idx[i], idx[i + 1]);
                if (mode == TINYGLTF_MODE_LINE_LOOP && n > 2) line(idx[n - 1], idx[0]);
                break;
            case TINYGLTF_MODE_TRIANGLE_STRIP:
                // p_i = {v_i, v_(i + 1 + i % 2), v_(i + 2 - i % 2)}: every other triangle swaps two corners to stay CCW.
                for (std::size_t i = 0; i + 2 < n; ++i)
                    if (i % 2 == 0) triangle(idx[i], idx[i + 1], idx[i + 2]);
                    else triangle(idx[i], idx[i + 2], idx[i + 1]);
                break;
            case TINYGLTF_MODE_TRIANGLE_FAN:
                for (std::size_t i = 0; i + 2 < n; ++i) triangle(idx[0], idx[i + 1], idx[i + 2]);
                break;
            default:
                if (n % 3 != 0) warn(what + ": TRIANGLES with " + std::to_string(n) + " indices, not a multiple of 3; the rest is ignored");
                for (std::size_t i = 0; i + 2 < n; i += 3) triangle(idx[i], idx[i + 1], idx[i + 2]);
                break;
        }
    }

    // [SECTION] Scene walk

    static glm::mat4 local_matrix(const tinygltf::Node& node) {
        if (node.matrix.size() == 16) {
            glm::dmat4 m;
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) m[c][r] = node.matrix[static_cast<std::size_t>(4 * c + r)];  // column-major
            return glm::mat4(m);
        }
        glm::dmat4 t(1.0), r(1.0), s(1.0);
        if (node.translation.size() == 3) t = glm::translate(glm::dmat4(1.0), glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
        if (node.rotation.size() == 4) {
            glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);  // glTF stores x, y, z, w
            const double len = glm::length(q);
            if (len > 0.0) r = glm::mat4_cast(q / len);
        }
        if (node.scale.size() == 3) s = glm::scale(glm::dmat4(1.0), glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
        return glm::mat4(t * r * s);
    }

    void add_camera(int index, const glm::mat4& world, int node) {
        const tinygltf::Camera& g = gltf_.cameras[static_cast<std::size_t>(index)];
        CameraDesc camera;
        camera.name = g.name.empty() ? "camera " + std::to_string(index) : g.name;
        camera.world_from_camera = world;
        const std::string what = "node " + std::to_string(node) + ": camera " + std::to_string(index) + ": ";
        if (g.type == "perspective") {
            const auto& p = g.perspective;
            if (!(p.yfov > 0.0) || !(p.znear > 0.0) || p.aspectRatio < 0.0 || (p.zfar != 0.0 && !(p.zfar > p.znear))) {
                warn(what + "invalid perspective parameters; camera ignored");
                return;
            }
            camera.perspective = true;
            camera.yfov = static_cast<float>(p.yfov);
            camera.aspect = static_cast<float>(p.aspectRatio);
            camera.znear = static_cast<float>(p.znear);
            camera.zfar = static_cast<float>(p.zfar);
        } else if (g.type == "orthographic") {
            const auto& o = g.orthographic;
            if (o.xmag == 0.0 || o.ymag == 0.0 || !(o.znear >= 0.0) || !(o.zfar > o.znear)) {
                warn(what + "invalid orthographic parameters; camera ignored");
                return;
            }
            camera.perspective = false;
            camera.xmag = static_cast<float>(o.xmag);
            camera.ymag = static_cast<float>(o.ymag);
            camera.znear = static_cast<float>(o.znear);
            camera.zfar = static_cast<float>(o.zfar);
        } else {
            warn(what + "unknown type '" + g.type + "'; camera ignored");
            return;
        }
        model_.cameras.push_back(std::move(camera));
    }

    void add_light(int index, const glm::mat4& world) {
        const tinygltf::Light& g = gltf_.lights[static_cast<std::size_t>(index)];
        LightDesc light;
        light.name = g.name.empty() ? "light " + std::to_string(index) : g.name;
        light.world_from_light = world;
        if (g.type == "directional") light.kind = LightDesc::Kind::Directional;
        else if (g.type == "spot") light.kind = LightDesc::Kind::Spot;
        else if (g.type == "point") light.kind = LightDesc::Kind::Point;
        else {
            warn("light " + std::to_string(index) + ": unknown type '" + g.type + "'; light ignored");
            return;
        }
        if (g.color.size() >= 3) light.color = {static_cast<float>(g.color[0]), static_cast<float>(g.color[1]), static_cast<float>(g.color[2])};
        light.intensity = static_cast<float>(g.intensity);
        light.range = static_cast<float>(g.range);
        light.inner_cone = static_cast<float>(g.spot.innerConeAngle);
        light.outer_cone = static_cast<float>(g.spot.outerConeAngle);
        model_.lights.push_back(std::move(light));
    }

    void walk_scene() {
        std::vector<int> roots;
        if (gltf_.defaultScene >= 0) roots = gltf_.scenes[static_cast<std::size_t>(gltf_.defaultScene)].nodes;
        else if (!gltf_.scenes.empty()) roots = gltf_.scenes.front().nodes;
        else {
            // No scene at all: draw every node nobody has as a child.
            std::vector<bool> is_child(gltf_.nodes.size(), false);
            for (const tinygltf::Node& n : gltf_.nodes)
                for (int c : n.children) is_child[static_cast<std::size_t>(c)] = true;
            for (std::size_t i = 0; i < gltf_.nodes.size(); ++i)
                if (!is_child[i]) roots.push_back(static_cast<int>(i));
        }
        if (!gltf_.skins.empty()) warn("skins are drawn in their node's rest pose (no skinning)");
        // Explicit stack: a deep hierarchy must not exhaust the call stack. Children are pushed in reverse so that
        // meshes come out in document order.
        std::vector<std::pair<int, glm::mat4>> stack;
        for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::mat4(1.0f)});
        std::map<std::pair<std::size_t, std::size_t>, std::optional<Mesh>> built;
        // Nodes may be shared (a DAG is not a cycle), so a small file could still ask for 2^n instances.
        constexpr std::size_t kMaxNodeInstances = std::size_t{1} << 20;
        std::size_t visited = 0;
        while (!stack.empty()) {
            if (++visited > kMaxNodeInstances)
                fail("the node hierarchy expands to more than " + std::to_string(kMaxNodeInstances) + " node instances");
            const auto [index, parent] = stack.back();
            stack.pop_back();
            const tinygltf::Node& node = gltf_.nodes[static_cast<std::size_t>(index)];
            const glm::mat4 world = parent * local_matrix(node);
            if (node.mesh >= 0) {
                const auto m = static_cast<std::size_t>(node.mesh);
                for (std::size_t p = 0; p < gltf_.meshes[m].primitives.size(); ++p) {
                    auto it = built.find({m, p});
                    if (it == built.end()) it = built.emplace(std::make_pair(m, p), build_primitive(m, p)).first;
                    if (!it->second) continue;
                    Mesh instance = *it->second;
                    instance.world_from_model = world;
                    model_.meshes.push_back(std::move(instance));
                }
            }
            if (node.camera >= 0) add_camera(node.camera, world, index);
            if (const int light = light_of(node); light >= 0) add_light(light, world);
            for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.push_back({*it, world});
        }
    }

    fs::path path_;
    std::string name_;
    LoadOptions options_;
    tinygltf::Model gltf_;
    Model model_;
    std::map<int, int> texture_of_image_;
    std::size_t primitives_without_position_ = 0, primitives_dropped_non_finite_ = 0;
};

}  // namespace

Model load_gltf(const fs::path& path, const LoadOptions& options) { return GltfReader(path, options).load(); }

}  // namespace app
