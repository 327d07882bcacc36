// lower_extension: the one rule that tells a file's kind by its name (docs/cli.md).
#include "core/formats/file_kind.h"

#include <gtest/gtest.h>

namespace shadelab {
namespace {

TEST(FileKind, TheExtensionKeepsItsDotInLowerCase) {
    EXPECT_EQ(lower_extension("gold.PNG"), ".png");
    EXPECT_EQ(lower_extension("thumbs/Gold.Exr"), ".exr");
    EXPECT_EQ(lower_extension("scene.glb"), ".glb");
}

TEST(FileKind, OnlyTheLastExtensionCounts) {
    EXPECT_EQ(lower_extension("archive.tar.GZ"), ".gz");
    EXPECT_EQ(lower_extension("a.d/materials.MTL"), ".mtl");
}

TEST(FileKind, NoExtensionIsEmpty) {
    EXPECT_EQ(lower_extension("/dev/null"), "");
    EXPECT_EQ(lower_extension("folder.d/README"), "");
    EXPECT_EQ(lower_extension(".hidden"), "");  // a leading dot names the file, not its kind
}

}  // namespace
}  // namespace shadelab
