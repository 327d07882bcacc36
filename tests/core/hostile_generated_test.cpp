// Structure-aware hostile inputs, built here rather than found by a fuzzer
// (docs/reliability.md): deep nesting, long arrays, long strings, huge numbers,
// and glTF counts and offsets at the ends of their integer types. Every input
// must be refused with the format's own error, or read, never crash; and an
// error never quotes more than a short part of the offending value.
#include "core/formats/gltf_io.h"
#include "core/formats/mtl_io.h"
#include "core/formats/preset_io.h"
#include "core/formats/preset_overrides.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace shadelab {
namespace {

std::string repeat(const std::string& s, std::size_t n) {
    std::string out;
    out.reserve(s.size() * n);
    for (std::size_t i = 0; i < n; ++i) out += s;
    return out;
}

std::string nested(std::size_t depth, const char* open, const char* close, const std::string& inner) {
    return repeat(open, depth) + inner + repeat(close, depth);
}

std::string in_material(const std::string& value) { return R"({"shadelab": 1, "material": {"kd": )" + value + "}}"; }

// Parses with both entry points; returns the error, "" when the preset loads.
std::string preset_outcome(const std::string& text) {
    std::string error;
    try {
        parse_preset(text, "gen.json");
    } catch (const PresetError& e) {
        error = e.what();
    }
    const std::vector<PresetError> problems = preset_problems(text, "gen.json");
    EXPECT_EQ(error.empty(), problems.empty()) << error;
    return error;
}

TEST(GeneratedPresets, DeepNestingAtEveryPlaceIsRefusedShort) {
    for (std::size_t depth : {65u, 1000u, 200000u}) {
        for (const auto& [open, close, inner] : {std::tuple{"[", "]", "1"}, std::tuple{"{\"a\":", "}", "1"}}) {
            const std::string value = nested(depth, open, close, inner);
            for (const std::string& text : {in_material(value), R"({"shadelab": 1, "x": )" + value + "}", value}) {
                const std::string error = preset_outcome(text);
                EXPECT_NE(error.find("nested deeper than 64 levels"), std::string::npos) << error.substr(0, 200);
                EXPECT_LT(error.size(), 200u);
            }
        }
    }
}

TEST(GeneratedPresets, LongArraysStringsAndNumbersAreQuotedShort) {
    const std::vector<std::string> values = {
        "[" + repeat("0.5,", 1000000) + "0.5]",              // a long array
        "\"" + std::string(8 << 20, 'z') + "\"",             // an 8 MiB string
        "\"" + repeat("\\u00e9", 200000) + "\"",             // escapes, each two bytes of UTF-8
        "1" + std::string(400, '0'),                         // a number beyond double
        "-" + std::string(5000, '9') + "e99999",             // and far beyond
        "[1e308, 1e308, 1e309]",
        "{" + repeat("\"k\":1,", 100000) + "\"k\":2}",       // many (duplicate) keys
    };
    for (const std::string& value : values) {
        const std::string error = preset_outcome(in_material(value));
        ASSERT_FALSE(error.empty()) << value.substr(0, 80);
        EXPECT_LT(error.size(), 200u) << error.substr(0, 300);
    }
    // A long unknown field is kept, not refused.
    EXPECT_EQ(preset_outcome(R"({"shadelab": 1, "extra": ")" + std::string(1 << 20, 'q') + "\"}"), "");
}

TEST(GeneratedOverrides, DeepAndLongValuesAreRefusedShort) {
    for (const std::string& value : {nested(100000, "[", "]", "1"), "[" + repeat("1,", 60000) + "1]",
                                     std::string(100000, 'w')}) {
        try {
            PresetEdits edits;
            edits.overrides.push_back(make_override("material.kd", value, "--set"));
            parse_preset(in_material("[0,0,0]"), "o.json", edits);
            ADD_FAILURE() << "accepted";
        } catch (const PresetError& e) {
            EXPECT_LT(std::string(e.what()).size(), 300u) << std::string(e.what()).substr(0, 300);
        }
    }
}

TEST(GeneratedMtl, LongNamesLinesAndNumbers) {
    const std::string long_name = "newmtl " + std::string(1 << 20, 'n') + "\nKd 1 1 1\n";
    EXPECT_EQ(parse_mtl(long_name, "n.mtl").size(), 1u);
    const std::string many = repeat("newmtl m\nKd 0.5 0.5 0.5\n", 100000);
    EXPECT_EQ(parse_mtl(many, "m.mtl").size(), 100000u);
    std::vector<std::string> warnings;
    const std::string huge = "newmtl h\nKd 1" + std::string(400, '0') + " -1e999 nan\nNs 1e999999\n";
    const std::vector<Preset> h = parse_mtl(huge, "h.mtl", &warnings);
    ASSERT_EQ(h.size(), 1u);
    EXPECT_LE(h[0].material->kd.r, 1.0);
    EXPECT_GE(h[0].material->kd.g, 0.0);
    EXPECT_FALSE(warnings.empty());
}

// A minimal glTF with one triangle, its numbers replaced by `accessor_count`,
// `byte_offset` and `byte_length`.
std::string gltf(const std::string& accessor_count, const std::string& byte_offset, const std::string& byte_length) {
    return R"({"asset": {"version": "2.0"},
      "buffers": [{"byteLength": )" + byte_length + R"(, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
      "bufferViews": [{"buffer": 0, "byteOffset": )" + byte_offset + R"(, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": )" + accessor_count + R"(, "type": "VEC3",
                     "min": [0, 0, 0], "max": [1, 1, 0]}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})";
}

TEST(GeneratedGltf, HugeCountsAndOffsetsAreRefusedByName) {
    // The triangle itself reads (the generator is right).
    EXPECT_EQ(parse_gltf_mesh(gltf("3", "0", "36"), "t.gltf").triangle_count(), 1u);
    const std::vector<std::string> huge = {"4294967295", "4294967296", "18446744073709551615", "9223372036854775807",
                                           "1e300", "-1"};
    for (const std::string& n : huge) {
        try {
            parse_gltf_mesh(gltf(n, "0", "36"), "h.gltf");
            ADD_FAILURE() << "accepted a count of " << n;
        } catch (const GltfError& e) {
            EXPECT_LT(std::string(e.what()).size(), 400u);
        }
        // A view's offset and a buffer's length are refused too: beyond the bytes there
        // are, or, for 1e300 and -1 (which tinygltf reads as absent), by their field.
        for (const std::string& text : {gltf("3", n, "36"), gltf("3", "0", n)}) {
            try {
                parse_gltf_mesh(text, "h.gltf");
                ADD_FAILURE() << "accepted " << n;
            } catch (const GltfError& e) {
                EXPECT_LT(std::string(e.what()).size(), 400u);
            }
        }
    }
    // Offsets that are no unsigned integer name their field (gltf_offsets.h).
    for (const std::string n : {"-1", "1e300", "4.5", "4.0", "\"8\"", "null", "18446744073709551616"}) {
        try {
            parse_gltf_mesh(gltf("3", n, "36"), "h.gltf");
            ADD_FAILURE() << "accepted a byteOffset of " << n;
        } catch (const GltfError& e) {
            EXPECT_EQ(std::string(e.what()), "h.gltf: bufferViews[0].byteOffset: expected an unsigned integer, got " + n +
                                                 " (tinygltf would read it as absent, 0)");
        }
    }
    std::string accessor_offset = gltf("3", "0", "36");
    accessor_offset.replace(accessor_offset.find(R"("componentType")"), 0, R"("byteOffset": -1, )");
    try {
        parse_gltf_mesh(accessor_offset, "a.gltf");
        ADD_FAILURE() << "accepted an accessor's byteOffset of -1";
    } catch (const GltfError& e) {
        EXPECT_STREQ(e.what(), "a.gltf: accessors[0].byteOffset: expected an unsigned integer, got -1 (tinygltf would read it as absent, 0)");
    }
    std::string stride = gltf("3", "0", "36");
    stride.replace(stride.find(R"("buffer": 0)"), 0, R"("byteStride": 1e300, )");  // in the view
    EXPECT_THROW(parse_gltf_mesh(stride, "s.gltf"), GltfError);
    // Offsets inside other objects (extras, extensions) are not the view's: left alone.
    std::string extras = gltf("3", "0", "36");
    extras.replace(extras.find(R"("buffer": 0)"), 0, R"("extras": {"byteOffset": -1}, )");
    EXPECT_EQ(parse_gltf_mesh(extras, "e.gltf").triangle_count(), 1u);

    // Deep extras are refused before tinygltf recurses into them.
    const std::string deep = gltf("3", "0", "36");
    const std::string with_extras = deep.substr(0, deep.size() - 1) + R"(, "extras": )" + nested(100000, "[", "]", "0") + "}";
    EXPECT_THROW(parse_gltf_mesh(with_extras, "d.gltf"), GltfError);
}

}  // namespace
}  // namespace shadelab
