// A CLI11 validator for options that take one of a few names, and the parse that the subcommands share.
#pragma once

#include "app/scene/error.h"

#include <CLI/CLI.hpp>

#include <cctype>
#include <iostream>
#include <map>
#include <string>

namespace app {

// Maps a name (any case) to its value. It shows the names in --help and names them again when the text is none of
// them, where CLI::CheckedTransformer would print its map's internals (and a one-byte enum as a raw character).
template <class E>
CLI::Validator choice_of(const std::map<std::string, E>& choices) {
    std::string names;
    for (const auto& [name, ignored] : choices) names += (names.empty() ? "" : "|") + name;
    return CLI::Validator(
        [choices, names](std::string& text) -> std::string {
            std::string key = text;
            for (char& ch : key) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
            const auto it = choices.find(key);
            if (it == choices.end()) return "'" + text + "' is not one of " + names;
            text = std::to_string(static_cast<int>(it->second));
            return {};
        },
        names);
}

inline const std::map<std::string, bool>& on_off_choices() {
    static const std::map<std::string, bool> choices{{"on", true}, {"off", false}};
    return choices;
}

// Parses a subcommand's arguments (`rendu report`, `rendu compare`): false when --help was asked for and printed; a
// UsageError of one line for anything CLI11 refuses.
inline bool parse_subcommand(CLI::App& cli, int argc, const char* const* argv) {
    try {
        cli.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::cout << cli.help();
        return false;
    } catch (const CLI::ParseError& e) {
        std::string message = e.what();
        for (char& ch : message) if (ch == '\n') ch = ' ';
        throw UsageError(message);
    }
    return true;
}

}  // namespace app
