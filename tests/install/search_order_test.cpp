// Where the shipped presets are looked for (docs/install.md): an explicit
// SHADELAB_PRESETS_DIR, then beside the executable, then the source tree for
// a binary in its build tree only.
#include "core/library/preset_library.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

namespace fs = std::filesystem;
using shadelab::choose_shipped_presets_dir;
using shadelab::shipped_presets_search;

namespace {

class SearchOrder : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() / ("shadelab-search-" + std::to_string(::getpid()));
        fs::remove_all(root_);
        fs::create_directories(root_ / "p" / "bin");
    }
    void TearDown() override { fs::remove_all(root_); }
    fs::path root_;
};

TEST_F(SearchOrder, AnExplicitFolderIsTheOnlyPlaceEvenWhenMissing) {
    fs::create_directories(root_ / "p" / "share" / "shadelab" / "presets");
    const auto search = shipped_presets_search((root_ / "nowhere").c_str(), root_ / "p" / "bin" / "shadelab");
    ASSERT_EQ(search.size(), 1u);
    EXPECT_EQ(search[0].origin, "SHADELAB_PRESETS_DIR");
    EXPECT_FALSE(search[0].exists);
    EXPECT_EQ(choose_shipped_presets_dir(search), root_ / "nowhere");
}

TEST_F(SearchOrder, AnEmptyVariableCountsAsUnset) {
    const auto search = shipped_presets_search("", root_ / "p" / "bin" / "shadelab");
    ASSERT_FALSE(search.empty());
    EXPECT_EQ(search[0].origin, "installed");
}

TEST_F(SearchOrder, AnInstalledBinaryFindsTheShareFolderBesideItsBin) {
    fs::create_directories(root_ / "p" / "share" / "shadelab" / "presets");
    const auto search = shipped_presets_search(nullptr, root_ / "p" / "bin" / "shadelab");
    ASSERT_FALSE(search.empty());
    EXPECT_EQ(search[0].path, root_ / "p" / "share" / "shadelab" / "presets");
    EXPECT_TRUE(search[0].exists);
    EXPECT_EQ(choose_shipped_presets_dir(search), root_ / "p" / "share" / "shadelab" / "presets");
}

TEST_F(SearchOrder, ABinaryOutsideTheBuildTreeIsNotOfferedTheSourceTree) {
    const auto search = shipped_presets_search(nullptr, root_ / "p" / "bin" / "shadelab");
    ASSERT_EQ(search.size(), 1u);
    EXPECT_EQ(search[0].origin, "installed");
    EXPECT_FALSE(search[0].exists);
    // Nothing exists: the installed place is named, so messages say where to look.
    EXPECT_EQ(choose_shipped_presets_dir(search), root_ / "p" / "share" / "shadelab" / "presets");
}

TEST_F(SearchOrder, ABuildTreeBinaryFallsBackToTheSourceTree) {
    const fs::path exe = fs::path(SHADELAB_TEST_BUILD_DIR) / "editor" / "shadelab";
    const auto search = shipped_presets_search(nullptr, exe);
    ASSERT_EQ(search.size(), 2u);
    EXPECT_EQ(search[0].origin, "installed");
    EXPECT_EQ(search[1].origin, "source tree");
    EXPECT_EQ(search[1].path, fs::path(SHADELAB_SOURCE_DIR) / "presets");
    EXPECT_TRUE(search[1].exists);
    EXPECT_EQ(choose_shipped_presets_dir(search), fs::path(SHADELAB_SOURCE_DIR) / "presets");
}

TEST_F(SearchOrder, AFolderBesideTheBuildTreeIsNotInsideIt) {
    // "/x/build-old" is not inside "/x/build": whole components are compared.
    const fs::path exe = fs::path(std::string(SHADELAB_TEST_BUILD_DIR) + "-elsewhere") / "bin" / "shadelab";
    const auto search = shipped_presets_search(nullptr, exe);
    ASSERT_EQ(search.size(), 1u);
    EXPECT_EQ(search[0].origin, "installed");
}

}  // namespace
