// Readable names for failing cases, built with a stream: g++ 12 at -O3 gives a false -Wrestrict on chains of
// std::string operator+ (GCC bug 105329), and the suite builds with -Werror.
#pragma once

#include <glm/vec2.hpp>

#include <sstream>
#include <string>

namespace test_names {

inline std::ostream& operator<<(std::ostream& out, const glm::ivec2& p) { return out << '(' << p.x << ", " << p.y << ')'; }

template <class... Parts>
std::string cat(const Parts&... parts) {
    std::ostringstream out;
    (out << ... << parts);
    return out.str();
}

}  // namespace test_names
