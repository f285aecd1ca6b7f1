// docs/handout.md, the index of the handout's 34 questions: one row per question, and every scene it names exists,
// loads and draws something.
#include "app/io/image_io.h"
#include "app/io/scene_json.h"
#include "app/render/renderer.h"
#include "app/scene/error.h"
#include "app/viewer/models/handout_scenes.h"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {
namespace fs = std::filesystem;

std::string handout_index() {
    std::ifstream file(fs::path(RENDU_DOCS_DIR) / "handout.md");
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

TEST(HandoutIndex, EveryQuestionHasOneRowWithAnAnswerAndACommand) {
    const std::string text = handout_index();
    ASSERT_FALSE(text.empty()) << "docs/handout.md is missing";
    std::map<int, int> rows;
    std::istringstream in(text);
    const std::regex row(R"(^\| (\d+) \| (.+?) \| (.+?) \| (.+) \|$)");
    for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (!std::regex_match(line, m, row)) continue;
        const int question = std::stoi(m[1]);
        ++rows[question];
        EXPECT_NE(m[4].str().find('`'), std::string::npos) << "question " << question << " has no command: " << line;
        const bool runs_something = m[4].str().find("rendu") != std::string::npos || m[4].str().find("ctest") != std::string::npos ||
                                    m[4].str().find("scripts/") != std::string::npos;
        EXPECT_TRUE(runs_something) << "question " << question << ": " << m[4];
    }
    for (int q = 1; q <= 34; ++q) EXPECT_EQ(rows[q], 1) << "question " << q;
    EXPECT_EQ(rows.size(), 34u);
}

TEST(HandoutIndex, EveryNamedSceneExistsAndRenders) {
    const std::string text = handout_index();
    std::set<std::string> names;
    const std::regex scene(R"(([A-Za-z0-9_]+)\.json)");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), scene); it != std::sregex_iterator(); ++it) names.insert((*it)[1]);
    EXPECT_GE(names.size(), 15u);
    const std::string shared = RENDU_SHARED_DIR;
    std::vector<fs::path> data_dirs;
    if (!shared.empty()) data_dirs.push_back(fs::path(shared) / "seed_data");
    int rendered = 0;
    std::vector<std::string> skipped;
    for (const std::string& name : names) {
        const fs::path path = fs::path(RENDU_ASSET_SCENE_DIR) / (name + ".json");
        ASSERT_TRUE(fs::exists(path)) << "docs/handout.md names " << name << ".json, which assets/scenes/ lacks";
        app::Scene loaded;
        try {
            loaded = app::load_scene(path, data_dirs);
        } catch (const app::InputError& e) {
            // The §7 scenes read the handout's data, which is not always beside the source tree.
            if (shared.empty() && std::string(e.what()).find("not found") != std::string::npos) {
                skipped.push_back(name);
                continue;
            }
            FAIL() << e.what();
        }
        raster::Framebuffer frame;
        app::render_frame(loaded, loaded.camera, loaded.settings, frame);
        ASSERT_EQ(frame.width(), loaded.width) << name;
        ASSERT_EQ(frame.height(), loaded.height) << name;
        const app::Rgb8Image image = app::to_rgb8(frame.color);
        const std::array<std::uint8_t, 3> background{raster::to_byte(loaded.background.r), raster::to_byte(loaded.background.g),
                                                     raster::to_byte(loaded.background.b)};
        std::size_t drawn = 0;
        for (std::size_t i = 0; i < image.rgb.size(); i += 3)
            drawn += image.rgb[i] != background[0] || image.rgb[i + 1] != background[1] || image.rgb[i + 2] != background[2];
        EXPECT_GT(drawn, 0u) << name << " draws nothing";
        ++rendered;
    }
    EXPECT_GE(rendered, shared.empty() ? 12 : 15);
    if (!skipped.empty()) GTEST_SKIP() << skipped.size() << " scenes need ../shared/seed_data, which is missing";
}

// The viewer's Handout panel marks the scenes that need the handout's data, to say how to give it when one fails:
// the mark must be right both ways.
TEST(HandoutIndex, TheViewersHandoutListKnowsWhichScenesNeedTheHandoutsData) {
    const std::string shared = RENDU_SHARED_DIR;
    int marked = 0;
    for (const app::viewer::HandoutScene& scene : app::viewer::handout_scenes()) {
        SCOPED_TRACE(scene.file);
        const fs::path path = fs::path(RENDU_ASSET_SCENE_DIR) / scene.file;
        if (scene.needs_handout_data) {
            ++marked;
            EXPECT_THROW(app::load_scene(path), app::InputError) << "marked as needing the handout's data, but loads without it";
            if (!shared.empty()) {
                EXPECT_NO_THROW(app::load_scene(path, {fs::path(shared) / "seed_data"}));
            }
        } else {
            EXPECT_NO_THROW(app::load_scene(path));
        }
    }
    EXPECT_GE(marked, 4);
}

}  // namespace
