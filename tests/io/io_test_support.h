// Shared by the io tests: where the model corpus is, a skip when it is absent, and small mesh measurements.
#pragma once

#include "app/scene/model.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace io_test {

inline std::filesystem::path shared_dir() { return std::filesystem::path(RENDU_SHARED_DIR); }
inline std::filesystem::path models_dir() { return shared_dir() / "models"; }
inline std::filesystem::path seed_dir() { return shared_dir() / "seed_data"; }

#define REQUIRE_SHARED_DATA()                                                                          \
    do {                                                                                               \
        if (!std::filesystem::exists(io_test::models_dir()))                                           \
            GTEST_SKIP() << "model corpus not found at " << io_test::models_dir().string();            \
    } while (false)

inline std::size_t triangle_count(const app::Model& model) {
    std::size_t n = 0;
    for (const app::Mesh& mesh : model.meshes) n += mesh.triangles.size();
    return n;
}

// Sum of triangle areas in model space (double: the corpus has coordinates up to 3e38).
inline double triangle_area(const app::Mesh& mesh) {
    double area = 0.0;
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::dvec3 a(mesh.positions[t.x]), b(mesh.positions[t.y]), c(mesh.positions[t.z]);
        area += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
    return area;
}

inline double triangle_area(const app::Model& model) {
    double area = 0.0;
    for (const app::Mesh& mesh : model.meshes) area += triangle_area(mesh);
    return area;
}

// Every index of every stream is in range and every stream is empty or one per position.
inline void expect_well_formed(const app::Model& model) {
    for (const app::Mesh& mesh : model.meshes) {
        const std::size_t n = mesh.positions.size();
        EXPECT_TRUE(mesh.normals.empty() || mesh.normals.size() == n) << mesh.name;
        EXPECT_TRUE(mesh.colors.empty() || mesh.colors.size() == n) << mesh.name;
        EXPECT_TRUE(mesh.uvs.empty() || mesh.uvs.size() == n) << mesh.name;
        for (const glm::uvec3& t : mesh.triangles) EXPECT_TRUE(t.x < n && t.y < n && t.z < n) << mesh.name;
        for (const glm::uvec2& l : mesh.lines) EXPECT_TRUE(l.x < n && l.y < n) << mesh.name;
        for (std::uint32_t p : mesh.points) EXPECT_LT(p, n) << mesh.name;
        for (const glm::vec3& normal : mesh.normals) EXPECT_NEAR(glm::length(normal), 1.0f, 1e-4f) << mesh.name;
        EXPECT_TRUE(mesh.material >= -1 && mesh.material < static_cast<int>(model.materials.size())) << mesh.name;
    }
    for (const app::Material& m : model.materials)
        EXPECT_TRUE(m.base_color_texture >= -1 && m.base_color_texture < static_cast<int>(model.textures.size())) << m.name;
}

inline void write_file(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
}

// A fresh folder under the system temporary directory, removed at scope end.
class TempDir {
public:
    explicit TempDir(const std::string& tag) {
        path_ = std::filesystem::temp_directory_path() /
                ("rendu-io-" + tag + "-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
                 std::to_string(reinterpret_cast<std::uintptr_t>(this)));
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

}  // namespace io_test
