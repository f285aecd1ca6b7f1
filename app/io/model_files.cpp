#include "app/io/model_files.h"

#include <cctype>

namespace app {

std::optional<std::string> model_file_refusal(const std::string& name) {
    constexpr const char* kRule = "a model names its files relative to its own folder (docs/scene.md)";
    if (name.rfind("file:", 0) == 0) return std::string("is a file: URI; ") + kRule;
    const bool drive = name.size() >= 2 && std::isalpha(static_cast<unsigned char>(name[0])) && name[1] == ':';
    if (name.front() == '/' || name.front() == '\\' || drive) return std::string("is an absolute path; ") + kRule;
    // scheme ":" as RFC 3986 writes it (http:, ftp:): a letter, then letters, digits, + - or .
    const std::size_t colon = name.find(':');
    if (colon != std::string::npos && colon > 1 && std::isalpha(static_cast<unsigned char>(name[0]))) {
        bool scheme = true;
        for (std::size_t i = 1; i < colon && scheme; ++i) {
            const unsigned char c = static_cast<unsigned char>(name[i]);
            scheme = std::isalnum(c) || c == '+' || c == '-' || c == '.';
        }
        if (scheme) return "is a " + name.substr(0, colon + 1) + " URI; rendu reads only files, and " + kRule;
    }
    return std::nullopt;
}

std::filesystem::path model_folder(const std::filesystem::path& model) {
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(model, ec);
    return (ec ? model : absolute).parent_path();
}

}  // namespace app
