// Hostile inputs to every file read (docs/reliability.md): devices, FIFOs,
// directories, files over their limit, JSON nested without end, and values
// too long to quote whole.
#include "core/formats/bounded_read.h"
#include "core/formats/gltf_io.h"
#include "core/formats/json_depth.h"
#include "core/formats/mtl_io.h"
#include "core/formats/preset_io.h"

#include "test_files.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <functional>

namespace shadelab {
namespace {

namespace fs = std::filesystem;

std::string message_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "(no error)";
}

// A sparse file of `size` bytes: its size is what is checked, no disk is spent.
fs::path sparse_file(const fs::path& path, std::uintmax_t size) {
    std::ofstream(path, std::ios::binary) << "{";
    fs::resize_file(path, size);
    return path;
}

TEST(BoundedRead, ReadsARegularFileWhole) {
    test::TempFolder dir;
    const fs::path file = dir / "a.json";
    std::ofstream(file, std::ios::binary) << std::string(100000, 'x');
    EXPECT_EQ(read_bounded(file, kPresetRead), std::string(100000, 'x'));
    EXPECT_EQ(read_bounded(file, {"test file", 100000}).size(), 100000u);
}

TEST(BoundedRead, RefusesAFileOverItsLimitNamingFileAndLimit) {
    test::TempFolder dir;
    const fs::path big = sparse_file(dir / "big.json", kMaxPresetBytes + 1);
    EXPECT_EQ(message_of([&] { read_bounded(big, kPresetRead); }),
              big.string() + ": larger than the 16 MiB limit of a preset file (docs/reliability.md)");
    EXPECT_EQ(message_of([&] { read_bounded(dir / "small", {"test file", 10}); }),
              (dir / "small").string() + ": cannot open the file (missing or unreadable)");
    std::ofstream(dir / "eleven", std::ios::binary) << "01234567890";
    EXPECT_EQ(message_of([&] { read_bounded(dir / "eleven", {"test file", 10}); }),
              (dir / "eleven").string() + ": larger than the 10 bytes limit of a test file (docs/reliability.md)");
    // Exactly at the limit is read.
    EXPECT_EQ(read_bounded(dir / "eleven", {"test file", 11}), "01234567890");
}

TEST(BoundedRead, RefusesDevicesFifosAndDirectories) {
    EXPECT_EQ(message_of([] { read_bounded("/dev/zero", kPresetRead); }), "/dev/zero: is a device, not a preset file: refused");
    EXPECT_EQ(message_of([] { read_bounded("/dev/null", kMtlRead); }), "/dev/null: is a device, not a MTL file: refused");
    test::TempFolder dir;
    const fs::path fifo = dir / "fifo";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    // Opening a FIFO with no writer would block: refusing it must not.
    EXPECT_EQ(message_of([&] { read_bounded(fifo, kGltfRead); }),
              fifo.string() + ": is a FIFO or socket, not a glTF file: refused");
    EXPECT_EQ(message_of([&] { read_bounded(dir.root(), kPresetRead); }),
              dir.root().string() + ": is a directory, not a preset file");
    EXPECT_EQ(message_of([] { check_bounded("/dev/zero", kImageRead); }), "/dev/zero: is a device, not a image: refused");
}

TEST(BoundedRead, AnEndlessDescriptorStopsAtTheLimit) {
    const int fd = ::open("/dev/zero", O_RDONLY);
    ASSERT_GE(fd, 0);
    EXPECT_EQ(message_of([&] { read_bounded_fd(fd, "standard input", {"preset file", 1 << 20}); }),
              "standard input: larger than the 1 MiB limit of a preset file (docs/reliability.md)");
    ::close(fd);
    // A pipe has no size: it is read up to the bound.
    int p[2];
    ASSERT_EQ(::pipe(p), 0);
    ASSERT_EQ(::write(p[1], "{}", 2), 2);
    ::close(p[1]);
    EXPECT_EQ(read_bounded_fd(p[0], "standard input", kPresetRead), "{}");
    ::close(p[0]);
}

TEST(BoundedRead, EveryFormatReadsThroughTheBound) {
    EXPECT_EQ(message_of([] { load_preset("/dev/zero"); }), "/dev/zero: is a device, not a preset file: refused");
    EXPECT_EQ(message_of([] { load_mtl("/dev/zero"); }), "/dev/zero: is a device, not a MTL file: refused");
    EXPECT_EQ(message_of([] { load_gltf_mesh("/dev/zero"); }), "/dev/zero: is a device, not a glTF file: refused");
    test::TempFolder dir;
    const fs::path preset = sparse_file(dir / "big.json", kMaxPresetBytes + 1);
    EXPECT_EQ(message_of([&] { load_preset(preset); }),
              preset.string() + ": larger than the 16 MiB limit of a preset file (docs/reliability.md)");
    const fs::path mtl = sparse_file(dir / "big.mtl", kMaxMtlBytes + 1);
    EXPECT_EQ(message_of([&] { load_mtl(mtl); }),
              mtl.string() + ": larger than the 16 MiB limit of a MTL file (docs/reliability.md)");
    const fs::path glb = sparse_file(dir / "big.glb", kMaxGltfBytes + 1);
    EXPECT_EQ(message_of([&] { load_gltf_mesh(glb); }),
              glb.string() + ": larger than the 256 MiB limit of a glTF file (docs/reliability.md)");
}

TEST(BoundedRead, AnExternalGltfBufferHasTheSameBound) {
    test::TempFolder dir;
    sparse_file(dir / "huge.bin", kMaxGltfBytes + 1);
    std::ofstream(dir / "a.gltf") << R"({"asset":{"version":"2.0"},"buffers":[{"uri":"huge.bin","byteLength":12}]})";
    const std::string message = message_of([&] { load_gltf_mesh(dir / "a.gltf"); });
    EXPECT_NE(message.find("huge.bin: larger than the 256 MiB limit of a glTF file"), std::string::npos) << message;
}

std::string nested(int depth, const std::string& inner = "1") {
    return std::string(static_cast<std::size_t>(depth), '[') + inner + std::string(static_cast<std::size_t>(depth), ']');
}

TEST(JsonDepth, CountsArraysAndObjectsButNotStrings) {
    EXPECT_EQ(json_too_deep(nested(64)), std::nullopt);
    EXPECT_EQ(json_too_deep(nested(65)), std::optional<std::size_t>(64));
    EXPECT_EQ(json_too_deep("{\"a\":{\"b\":[[]]}}", 3), std::optional<std::size_t>(11));
    // Brackets inside strings, escaped quotes included, are text.
    EXPECT_EQ(json_too_deep("[\"[[[[\\\"[[[[\"]", 1), std::nullopt);
    EXPECT_EQ(json_too_deep("[[1],[2],[3]]", 2), std::nullopt);
}

TEST(JsonDepth, ADeepPresetIsRefusedBeforeAnythingElse) {
    // 200 000 nested arrays used to exhaust the stack in the error message.
    const std::string text = "{\"shadelab\":1,\"material\":" + nested(200000) + "}";
    EXPECT_EQ(message_of([&] { parse_preset(text, "deep.json"); }),
              "deep.json: line 1, column 89: invalid JSON: nested deeper than 64 levels (docs/reliability.md)");
    const std::vector<PresetError> problems = preset_problems(text, "deep.json");
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_NE(std::string(problems[0].what()).find("nested deeper than 64 levels"), std::string::npos);
    // 64 levels is still JSON; here it is a wrong value, quoted short.
    const std::string ok_depth = "{\"shadelab\":1,\"material\":{\"kd\":" + nested(62) + "}}";
    const std::string message = message_of([&] { parse_preset(ok_depth, "p.json"); });
    EXPECT_EQ(message.find("nested deeper"), std::string::npos) << message;
}

TEST(ErrorMessages, QuoteAtMostFortyCharactersOfAValue) {
    const std::string long_string = "{\"shadelab\":1,\"material\":{\"kd\":\"" + std::string(1000000, 'a') + "\"}}";
    const std::string m1 = message_of([&] { parse_preset(long_string, "s.json"); });
    EXPECT_EQ(m1, "s.json: material.kd: expected an array of 3 numbers in [0,1], got \"" + std::string(36, 'a') + "...");
    std::string long_array = "{\"shadelab\":1,\"material\":{\"kd\":[";
    for (int i = 0; i < 100000; ++i) long_array += (i ? ",1234567" : "1234567");
    long_array += "]}}";
    const std::string m2 = message_of([&] { parse_preset(long_array, "a.json"); });
    EXPECT_EQ(m2, "a.json: material.kd: expected an array of 3 numbers in [0,1], got [1234567,1234567,1234567,1234567,1234...");
    // A multi-byte character is never cut in the middle of the JSON quoted.
    const std::string accents = "{\"shadelab\":1,\"material\":{\"kd\":{\"" + std::string(20, 'x') + "\":\"" +
                                std::string(10, 'x') + "\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9\"}}}";
    EXPECT_NE(message_of([&] { parse_preset(accents, "u.json"); }).find("got {\"xxxxxxxxxxxxxxxxxxxx\":\"xxxxxxxxxx"),
              std::string::npos);
}

}  // namespace
}  // namespace shadelab
