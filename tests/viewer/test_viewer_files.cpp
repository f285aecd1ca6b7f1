// The viewer's Handout list, its file picker and the step windows' first places, without GL.
#include "app/viewer/models/file_browser.h"
#include "app/viewer/models/handout_scenes.h"
#include "app/viewer/models/step_window_places.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;
using app::viewer::FileBrowserEntry;

TEST(HandoutScenes, ListEveryAssetSceneOnceInTheHandoutsOrder) {
    std::map<std::string, int> listed;
    int last_section = 0;
    for (const app::viewer::HandoutScene& scene : app::viewer::handout_scenes()) {
        ++listed[scene.file];
        EXPECT_TRUE(fs::is_regular_file(fs::path(RENDU_ASSET_SCENE_DIR) / scene.file)) << scene.file;
        const std::string section = scene.section;
        ASSERT_EQ(section.rfind("§", 0), 0u) << section;
        const int number = std::stoi(section.substr(std::string("§").size()));
        EXPECT_GE(number, last_section) << scene.file << " is out of the handout's order";
        last_section = number;
    }
    int files = 0;
    for (const auto& entry : fs::directory_iterator(RENDU_ASSET_SCENE_DIR)) {
        if (entry.path().extension() != ".json") continue;
        ++files;
        EXPECT_EQ(listed[entry.path().filename().string()], 1) << entry.path().filename() << " is listed "
                                                               << listed[entry.path().filename().string()] << " times";
    }
    EXPECT_EQ(static_cast<int>(listed.size()), files);
    EXPECT_GE(files, 20);
}

TEST(HandoutScenes, AssetsAreFoundFromTheBuildTree) {
    const auto dir = app::viewer::asset_scenes_dir();
    ASSERT_TRUE(dir.has_value());
    EXPECT_TRUE(fs::equivalent(*dir, RENDU_ASSET_SCENE_DIR));
}

TEST(HandoutScenes, TheMissingDataMessageSaysHowToGiveIt) {
    const std::string message = app::viewer::missing_handout_data_message("a.json: dino.obj: no such file");
    EXPECT_EQ(message.rfind("a.json: dino.obj: no such file", 0), 0u);
    EXPECT_NE(message.find("--data"), std::string::npos);
    EXPECT_NE(message.find("RENDU_DATA"), std::string::npos);
}

class FileBrowser : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("rendu_file_browser_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "Zed");
        fs::create_directories(dir_ / "alpha");
        fs::create_directories(dir_ / ".hidden_folder");
        for (const char* name : {"b.json", "A.OBJ", "model.glb", "scene.gltf", "notes.txt", ".hidden.json", "image.png"})
            std::ofstream(dir_ / name) << "x";
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

std::vector<std::string> names(const std::vector<FileBrowserEntry>& entries) {
    std::vector<std::string> out;
    for (const FileBrowserEntry& e : entries) out.push_back(e.name + (e.is_folder ? "/" : ""));
    return out;
}

TEST_F(FileBrowser, ListsFoldersThenOpenableFilesWithoutHiddenOnes) {
    const app::viewer::FolderListing listing = app::viewer::list_folder(dir_);
    EXPECT_TRUE(listing.error.empty()) << listing.error;
    EXPECT_TRUE(listing.folder.is_absolute());
    EXPECT_EQ(names(listing.entries),
              (std::vector<std::string>{"../", "alpha/", "Zed/", "A.OBJ", "b.json", "model.glb", "scene.gltf"}));
}

TEST_F(FileBrowser, AFolderThatCannotBeReadSaysWhyAndKeepsTheWayUp) {
    const app::viewer::FolderListing listing = app::viewer::list_folder(dir_ / "missing");
    EXPECT_NE(listing.error.find("missing"), std::string::npos) << listing.error;
    EXPECT_EQ(names(listing.entries), (std::vector<std::string>{"../"}));
}

TEST(FileBrowserRoot, HasNoWayUp) {
    const app::viewer::FolderListing listing = app::viewer::list_folder("/");
    ASSERT_FALSE(listing.entries.empty());
    EXPECT_NE(listing.entries.front().name, "..");
}

TEST(StepWindowPlaces, TheTwoWindowsNeverCoverEachOtherAndStayInTheWindow) {
    using app::viewer::StepWindow;
    for (const glm::vec2 viewport : {glm::vec2(1280, 720), glm::vec2(1920, 1080), glm::vec2(1000, 700), glm::vec2(900, 600)}) {
        SCOPED_TRACE(testing::Message() << viewport.x << " x " << viewport.y);
        const auto a = app::viewer::step_window_place(StepWindow::Bresenham, viewport, 456.0f);
        const auto b = app::viewer::step_window_place(StepWindow::Scanline, viewport, 456.0f);
        const bool apart = a.position.x + a.size.x <= b.position.x || b.position.x + b.size.x <= a.position.x ||
                           a.position.y + a.size.y <= b.position.y || b.position.y + b.size.y <= a.position.y;
        EXPECT_TRUE(apart);
        for (const auto& place : {a, b}) {
            EXPECT_GE(place.position.x, 456.0f);
            EXPECT_LE(place.position.x + place.size.x, viewport.x);
            EXPECT_LE(place.position.y + place.size.y, viewport.y);
            EXPECT_GE(place.size.x, 300.0f);
            EXPECT_GE(place.size.y, 200.0f);
        }
    }
}

}  // namespace
