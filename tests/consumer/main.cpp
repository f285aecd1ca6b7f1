// Renders a model's colour, depth and mesh ids through librendu, writes the colour as a binary PPM, and prints what
// the buffers hold. Usage: depth_and_ids [MODEL] OUT.ppm (no model: the built-in scene).
#include <rendu/rendu.h>

#include <cmath>
#include <cstdio>
#include <set>

int main(int argc, char** argv) {
    if (argc < 2) return std::fprintf(stderr, "usage: depth_and_ids [MODEL] OUT.ppm\n"), 2;
    try {
        const rendu::Scene scene = argc > 2 ? rendu::Scene::load(argv[1], true) : rendu::Scene::built_in();
        rendu::RenderOptions options;
        options.width = 64;
        options.height = 48;
        options.aovs = {"depth", "mesh_id"};
        const rendu::Frame frame = rendu::render(scene, options);
        std::FILE* out = std::fopen(argv[argc - 1], "wb");
        if (!out) return std::perror(argv[argc - 1]), 1;
        std::fprintf(out, "P6\n%d %d\n255\n", frame.width, frame.height);
        std::fwrite(frame.color.data(), 1, frame.color.size(), out);
        std::fclose(out);
        std::set<unsigned> ids;
        float nearest = INFINITY;
        for (std::size_t i = 0; i < frame.mesh_id.size(); ++i) {
            ids.insert(frame.mesh_id[i]);
            nearest = std::fmin(nearest, frame.depth[i]);
        }
        std::printf("%zu meshes, %zu ids, nearest %.3f\n", scene.mesh_count(), ids.size(), nearest);
    } catch (const rendu::Error& e) {
        return std::fprintf(stderr, "depth_and_ids: %s\n", e.what()), 1;
    }
    return 0;
}
