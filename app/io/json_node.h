// A JSON value with the key path that led to it, so that every error names the file and where the problem is.
#pragma once

#include "app/scene/error.h"
#include "raster/bresenham.h"
#include "raster/color.h"

#include <nlohmann/json.hpp>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cmath>
#include <initializer_list>
#include <map>
#include <set>
#include <string>

namespace app {

// A JSON value with the key path that led to it, so that every error says where it is.
class Node {
    using json = nlohmann::json;

public:
    Node(const json& value, std::string path, const std::string& file) : value_(value), path_(std::move(path)), file_(file) {}
    // A node refers to its value and its file name, which must outlive it: temporaries are refused.
    Node(json&&, std::string, const std::string&) = delete;
    Node(const json&, std::string, std::string&&) = delete;

    [[noreturn]] void fail(const std::string& problem) const {
        throw InputError(file_ + ": " + (path_.empty() ? "" : path_ + ": ") + problem);
    }
    const json& value() const { return value_; }
    bool has(const char* key) const { return value_.contains(key); }

    Node at(const char* key) const {
        if (!value_.contains(key)) fail(std::string("missing key '") + key + "'");
        return child(key);
    }
    Node child(const char* key) const { return {value_.at(key), path_.empty() ? key : path_ + "." + key, file_}; }
    Node item(std::size_t i) const { return {value_.at(i), path_ + "[" + std::to_string(i) + "]", file_}; }

    void expect_object(std::initializer_list<const char*> allowed) const {
        if (!value_.is_object()) fail("expected an object");
        const std::set<std::string> names(allowed.begin(), allowed.end());
        for (const auto& [key, ignored] : value_.items())
            if (!names.count(key)) fail("unknown key '" + key + "'");
    }
    std::size_t array_size(std::size_t min, std::size_t max, const char* what) const {
        if (!value_.is_array() || value_.size() < min || value_.size() > max) fail(std::string("expected ") + what);
        return value_.size();
    }
    float number() const {
        if (!value_.is_number()) fail("expected a number");
        const double v = value_.get<double>();
        if (!std::isfinite(v) || std::abs(v) > 3.0e38) fail("number out of range");
        return static_cast<float>(v);
    }
    int integer(long lo, long hi) const {
        if (!value_.is_number()) fail("expected an integer");
        const double v = value_.get<double>();
        if (v != std::floor(v)) fail("expected an integer, got " + value_.dump());
        if (v < static_cast<double>(lo) || v > static_cast<double>(hi))
            fail(value_.dump() + " outside " + std::to_string(lo) + ".." + std::to_string(hi));
        return static_cast<int>(v);
    }
    raster::Color color() const {
        array_size(3, 3, "a colour [r, g, b]");
        return {item(0).number(), item(1).number(), item(2).number()};
    }
    glm::ivec2 pixel() const {
        array_size(2, 2, "a point [x, y] in pixels");
        constexpr long m = raster::kMaxClassicCoordinate;
        return {item(0).integer(-m, m), item(1).integer(-m, m)};
    }
    glm::vec3 vec3() const {
        array_size(3, 3, "3 numbers [x, y, z]");
        return {item(0).number(), item(1).number(), item(2).number()};
    }
    bool boolean() const {
        if (!value_.is_boolean()) fail("expected true or false");
        return value_.get<bool>();
    }
    float number_in(float lo, float hi) const {
        const float v = number();
        if (v < lo || v > hi) fail(value_.dump() + " outside " + format(lo) + ".." + format(hi));
        return v;
    }
    // One of the names of `choices`.
    template <class E>
    E choice(const std::map<std::string, E>& choices) const {
        if (value_.is_string())
            if (const auto it = choices.find(value_.get<std::string>()); it != choices.end()) return it->second;
        std::string names;
        for (const auto& [name, ignored] : choices) names += (names.empty() ? "" : "|") + name;
        fail("expected one of " + names + ", got " + value_.dump());
    }
    std::array<glm::ivec2, 3> three_pixels() const {
        array_size(3, 3, "3 points [[x, y], [x, y], [x, y]]");
        return {item(0).pixel(), item(1).pixel(), item(2).pixel()};
    }

private:
    static std::string format(float v) {
        std::string s = std::to_string(v);
        s.erase(s.find_last_not_of('0') + 1);
        if (!s.empty() && s.back() == '.') s.pop_back();
        return s;
    }
    const json& value_;
    std::string path_;
    const std::string& file_;
};


}  // namespace app
