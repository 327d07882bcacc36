#include "core/formats/mtl_io.h"

#include "test_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace shadelab {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = SHADELAB_SOURCE_DIR;

TEST(MtlImport, AHandWrittenFileWithSeveralMaterials) {
    std::vector<std::string> warnings;
    const std::vector<Preset> p = load_mtl(kSource / "tests" / "data" / "hand-written.mtl", &warnings);
    ASSERT_EQ(p.size(), 4u);
    // Named as in the file, in file order, material-only.
    EXPECT_EQ(p[0].name, "Gold");
    EXPECT_EQ(p[1].name, "matte red");
    EXPECT_EQ(p[2].name, "too/bright");
    EXPECT_EQ(p[3].name, "Glass");
    for (const Preset& preset : p) {
        EXPECT_TRUE(preset.material);
        EXPECT_FALSE(preset.scene);
    }
    // Gold: Ka, Kd, Ks, Ns exactly as written (the decimal's own double, bit for bit).
    const Material& gold = *p[0].material;
    EXPECT_EQ(gold.ka, Color(0.24725, 0.1995, 0.0745));
    EXPECT_EQ(gold.kd, Color(0.75164, 0.60648, 0.22648));
    EXPECT_EQ(gold.ks, Color(0.628281, 0.555802, 0.366065));
    EXPECT_EQ(gold.shininess, 51.2);
    // matte red: illum 1 has no highlight, so ks = 0 whatever Ks says.
    EXPECT_EQ(p[1].material->ka, Color(0.1, 0, 0));
    EXPECT_EQ(p[1].material->kd, Color(0.8, 0.1, 0.1));
    EXPECT_EQ(p[1].material->ks, Color(0, 0, 0));
    EXPECT_EQ(p[1].material->shininess, 10);
    // too/bright: Kd clamped into [0,1]; Ns 0 is no exponent, replaced by a tiny one.
    EXPECT_EQ(p[2].material->kd, Color(1, 0.5, 0));
    EXPECT_EQ(p[2].material->ks, Color(1, 1, 1));
    EXPECT_EQ(p[2].material->shininess, 1e-6);
    // Glass: no Ka line reads as 0; illum 4 is imported as illum 2.
    EXPECT_EQ(p[3].material->ka, Color(0, 0, 0));
    EXPECT_EQ(p[3].material->ks, Color(0.9, 0.9, 0.9));
    EXPECT_EQ(p[3].material->shininess, 250);

    const std::string file = (kSource / "tests" / "data" / "hand-written.mtl").string();
    const std::vector<std::string> expected = {
        file + ": matte red: illum 1 (no specular highlight): Ks is ignored, ks = 0",
        file + ": too/bright: Kd[0] 1.5 is outside [0,1]; using 1",
        file + ": too/bright: Kd[2] -0.25 is outside [0,1]; using 0",
        file + ": too/bright: Ns 0 is not an exponent > 0; using 0.000001 (spec = x^0.000001, about 1)",
        file + ": Glass: illum 4: reflection, refraction and transparency are not part of this model; imported as illum 2",
        file + ": Glass: d (dissolve) 0.3: transparency is not part of this model; ignored",
    };
    EXPECT_EQ(warnings, expected);
}

TEST(MtlImport, TextWithoutMaterialsIsAnError) {
    for (const char* text : {"", "# only a comment\n", "Kd 1 1 1\n", "\x7f" "ELF\x01\x02garbage"}) {
        try {
            parse_mtl(text, "empty.mtl");
            FAIL() << text;
        } catch (const MtlError& e) {
            EXPECT_EQ(std::string(e.what()), "empty.mtl: no material (no \"newmtl NAME\" line) in the file");
        }
    }
    EXPECT_THROW(load_mtl("/nonexistent/x.mtl"), MtlError);
}

TEST(MtlExport, WritesTheDocumentedMapping) {
    Material m;
    m.ka = {0.1, 0.2, 0.3};
    m.kd = {1, 0.5, 0};
    m.ks = {0.25, 0.25, 0.25};
    m.shininess = 51.2;
    const std::string text = format_mtl("My gold", m, "line one\nline two");
    EXPECT_NE(text.find("# line one\n# line two\n# name: My gold\nnewmtl My_gold\nKa 0.1 0.2 0.3\nKd 1 0.5 0\nKs 0.25 0.25 0.25\nNs 51.2\nillum 2\n"),
              std::string::npos)
        << text;
    m.ks = Color(0.0);
    EXPECT_NE(format_mtl("matte", m).find("\nKs 0 0 0\nNs 51.2\nillum 1\n"), std::string::npos);
    // A name is one word in MTL; the name as shown is a comment before it.
    EXPECT_NE(format_mtl("two\nlines", m).find("# name: two lines\nnewmtl two_lines\n"), std::string::npos);
    // A name that is one word already gets no comment.
    EXPECT_EQ(format_mtl("matte", m).find("# name:"), std::string::npos);
}

TEST(MtlExport, NamesAreOneWordThatEveryReaderSplitsTheSame) {
    EXPECT_EQ(mtl_name("Black rubber"), "Black_rubber");
    EXPECT_EQ(mtl_name("a\tb\rc\nd e"), "a_b_c_d_e");
    EXPECT_EQ(mtl_name("too/bright"), "too/bright");
    EXPECT_EQ(mtl_name(""), "material");
    EXPECT_EQ(mtl_name("Gold"), "Gold");
}

// The first word of each newmtl line, as the simplest MTL readers take it.
std::vector<std::string> first_word_names(const std::string& text) {
    std::vector<std::string> names;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("newmtl ", 0) != 0) continue;
        const std::string rest = line.substr(7);
        names.push_back(rest.substr(0, rest.find(' ')));
    }
    return names;
}

TEST(MtlRoundTrip, ANameWithBlanksComesBackFromEveryReader) {
    Material m;
    m.kd = {0.02, 0.02, 0.02};
    const std::string text = format_mtl("Black rubber", m) + format_mtl("Gold", m) + format_mtl("red  and\tblue", m);
    EXPECT_NE(text.find("# name: Black rubber\nnewmtl Black_rubber\n"), std::string::npos) << text;
    // A reader that splits at the first blank sees the same three materials.
    EXPECT_EQ(first_word_names(text), (std::vector<std::string>{"Black_rubber", "Gold", "red__and_blue"}));
    // tinyobjloader (through our reader) sees them too, and the comments restore the names shown.
    const std::vector<Preset> back = parse_mtl(text, "names.mtl");
    ASSERT_EQ(back.size(), 3u);
    EXPECT_EQ(back[0].name, "Black rubber");
    EXPECT_EQ(back[1].name, "Gold");
    EXPECT_EQ(back[2].name, "red  and\tblue");
    EXPECT_EQ(back[0].material->kd, Color(0.02, 0.02, 0.02));
    // A "# name:" comment that does not match its newmtl word is only a comment.
    const std::vector<Preset> other = parse_mtl("# name: Something else\nnewmtl Gold\nKd 1 1 1\n", "other.mtl");
    ASSERT_EQ(other.size(), 1u);
    EXPECT_EQ(other[0].name, "Gold");
}

// Export -> import gives back every shipped material exactly.
TEST(MtlRoundTrip, ExportThenImportIsTheIdentity) {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(kSource / "presets" / "materials")) {
        const Preset original = load_preset(entry.path());
        const std::vector<Preset> back = parse_mtl(format_mtl(original.name, *original.material), "x.mtl");
        ASSERT_EQ(back.size(), 1u);
        EXPECT_EQ(back[0].name, original.name);
        const Material &a = *original.material, &b = *back[0].material;
        EXPECT_EQ(b.ka, a.ka) << entry.path();
        EXPECT_EQ(b.kd, a.kd) << entry.path();
        EXPECT_EQ(b.ks, a.ks) << entry.path();
        EXPECT_EQ(b.shininess, a.shininess) << entry.path();
        ++count;
    }
    EXPECT_EQ(count, 24);
    // Several materials in one file, and values needing all 17 digits, which the
    // MTL parser (tinyobjloader) reads back to within a few units in the last place.
    Material odd;
    odd.kd = {1.0 / 3.0, 0.1, 0.7000000000000001};
    odd.shininess = 12.345678901234567;
    const std::vector<Preset> back = parse_mtl(format_mtl("a", Material{}) + format_mtl("b", odd), "two.mtl");
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[1].name, "b");
    for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(back[1].material->kd[c], odd.kd[c]);
    EXPECT_DOUBLE_EQ(back[1].material->shininess, odd.shininess);
}

}  // namespace
}  // namespace shadelab

namespace shadelab {
namespace {

// Ke, the emission (docs/presets.md, "MTL interchange"): written only when not zero, read
// as it is (it may exceed 1), a negative channel read as 0 with a warning.
TEST(MtlEmission, KeIsReadAndWritten) {
    Material glowing;
    glowing.emission = {0.25, 1.5, 0};
    const std::string text = format_mtl("glow", glowing);
    EXPECT_NE(text.find("\nKe 0.25 1.5 0\n"), std::string::npos) << text;
    EXPECT_EQ(format_mtl("plain", Material{}).find("Ke"), std::string::npos);
    EXPECT_EQ(parse_mtl(text, "glow.mtl")[0].material->emission, glowing.emission);
    std::vector<std::string> warnings;
    const auto back = parse_mtl("newmtl m\nKd 1 1 1\nKe 0.5 -1 0.125\n", "m.mtl", &warnings);
    EXPECT_EQ(back[0].material->emission, Color(0.5, 0, 0.125));
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0], "m.mtl: m: Ke[1] -1 is not >= 0; using 0");
}

}  // namespace
}  // namespace shadelab
