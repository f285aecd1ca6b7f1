// The rule for the files a model names (glTF buffers and images, OBJ material libraries, MTL textures), the same
// however the model itself was named (docs/scene.md, "Files a model names"): a relative path, resolved against the
// model's own folder made absolute, `..` allowed; an absolute path, a file: URI or any other URI scheme is refused,
// so that a model from elsewhere cannot make rendu read a file of the machine's it did not ship with.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace app {

// Why `name` (as the model writes it) breaks the rule, as the end of a sentence; nothing when it keeps it.
std::optional<std::string> model_file_refusal(const std::string& name);

// The folder a model's files are resolved against: the model's own, absolute.
std::filesystem::path model_folder(const std::filesystem::path& model);

}  // namespace app
