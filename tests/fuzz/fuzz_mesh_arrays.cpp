// Meshes given as arrays (rendu::Mesh, what the library and the Python module hand over) through mesh_from_arrays and
// the fit that Scene::from_meshes may apply. The first bytes pick each array's length, so that lengths that do not fit
// the vertex count are tried as often as ones that do; the rest are the values: floats of any bits (NaN, infinities,
// denormals, 1e38) and indices of any size. rendu::Error is the clean refusal.
#include "app/api/mesh_arrays.h"
#include "app/scene/mesh_bounds.h"
#include "fuzz_support.h"

#include <cstring>
#include <vector>

namespace {

struct Reader {
    const std::uint8_t* data;
    std::size_t size;
    std::uint8_t byte() { return size ? (--size, *data++) : 0; }
    std::uint32_t word() {
        std::uint32_t w = 0;
        const std::size_t n = std::min<std::size_t>(4, size);
        std::memcpy(&w, data, n);
        data += n;
        size -= n;
        return w;
    }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Reader in{data, size};
    const std::size_t vertices = in.byte() % 64;
    // 0: the fitting length; otherwise a length off by a few, or an empty array.
    const auto length = [&](std::size_t fitting) {
        const std::uint8_t pick = in.byte();
        return pick < 160 ? fitting : pick < 200 ? 0 : fitting + (pick % 5) - 2 + (fitting < 2 ? 2 : 0);
    };
    rendu::Mesh m;
    m.positions.resize(length(3 * vertices));
    m.triangles.resize(length(3 * (in.byte() % 96)));
    m.normals.resize(in.byte() & 1 ? length(3 * vertices) : 0);
    m.uvs.resize(in.byte() & 1 ? length(2 * vertices) : 0);
    m.colors.resize(in.byte() & 1 ? length(3 * vertices) : 0);
    const bool fit = in.byte() & 1;
    for (std::vector<float>* v : {&m.positions, &m.normals, &m.uvs, &m.colors})
        for (float& f : *v) {
            const std::uint32_t bits = in.word();
            std::memcpy(&f, &bits, sizeof f);
        }
    for (std::uint32_t& i : m.triangles) {
        const std::uint32_t w = in.word();
        i = (w >> 31) ? w : w % std::max<std::size_t>(vertices, 1);  // mostly in range, sometimes anything
    }
    try {
        app::Model model;
        model.meshes.push_back(app::mesh_from_arrays(m, 0));
        if (fit) app::auto_fit(model);
    } catch (const rendu::Error&) {
    }
    return 0;
}
