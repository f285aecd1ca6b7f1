// The buffers that --aov writes beside the colour (docs/aov.md): which ones a frame asks for, and their names.
#pragma once

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace app {

enum class Aov : unsigned { Depth, Normal, Position, Uv, MeshId, TriangleId };

// In the order the files are written and --help lists them.
inline constexpr std::array<std::pair<std::string_view, Aov>, 6> kAovNames = {{{"depth", Aov::Depth},
                                                                               {"normal", Aov::Normal},
                                                                               {"position", Aov::Position},
                                                                               {"uv", Aov::Uv},
                                                                               {"mesh_id", Aov::MeshId},
                                                                               {"triangle_id", Aov::TriangleId}}};

inline std::optional<Aov> aov_from_name(std::string_view name) {
    for (const auto& [n, a] : kAovNames)
        if (n == name) return a;
    return std::nullopt;
}

inline std::string_view aov_name(Aov aov) { return kAovNames[static_cast<unsigned>(aov)].first; }

// "depth, normal, position, uv, mesh_id, triangle_id", for messages.
inline std::string aov_name_list() {
    std::string s;
    for (const auto& [n, a] : kAovNames) (s += s.empty() ? "" : ", ") += n;
    return s;
}

struct AovSet {
    unsigned bits = 0;
    bool has(Aov a) const { return (bits >> static_cast<unsigned>(a)) & 1u; }
    void add(Aov a) { bits |= 1u << static_cast<unsigned>(a); }
    bool empty() const { return bits == 0; }
    // The attributes rebuilt from each pixel's triangle, beyond its id and depth.
    bool needs_attributes() const { return has(Aov::Normal) || has(Aov::Position) || has(Aov::Uv); }
    friend bool operator==(const AovSet&, const AovSet&) = default;
};

// "depth,mesh_id": the set, or nullopt with `problem` naming the first name that is none of kAovNames.
inline std::optional<AovSet> parse_aov_list(std::string_view text, std::string& problem) {
    AovSet set;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        const std::string_view name = text.substr(start, comma - start);
        const std::optional<Aov> aov = aov_from_name(name);
        if (!aov) {
            problem = "unknown buffer '" + std::string(name) + "'; the buffers are " + aov_name_list();
            return std::nullopt;
        }
        set.add(*aov);
        start = comma + 1;
    }
    return set;
}

}  // namespace app
