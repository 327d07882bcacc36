// A walk over the JSON text of a glTF file that keeps the raw text of the
// fields it checks (core/formats/gltf_offsets.h). It reads only what it
// needs: a malformed document ends the walk, and tinygltf then reports it.
#include "core/formats/gltf_offsets.h"

#include "core/formats/gltf_io.h"

#include <cctype>
#include <cstdint>
#include <optional>

namespace shadelab {

namespace {

struct Malformed {};  // the walk stops; tinygltf gives the message

class Walker {
public:
    explicit Walker(std::string_view text) : text_(text) {}

    void space() {
        while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
    }
    bool next_is(char c) {
        space();
        return at_ < text_.size() && text_[at_] == c;
    }
    void expect(char c) {
        if (!next_is(c)) throw Malformed{};
        ++at_;
    }
    // A string's content, escapes kept as written (keys here are plain ASCII).
    std::string_view string() {
        expect('"');
        const std::size_t begin = at_;
        while (at_ < text_.size() && text_[at_] != '"') at_ += text_[at_] == '\\' ? 2 : 1;
        if (at_ >= text_.size()) throw Malformed{};
        return text_.substr(begin, at_++ - begin);
    }
    // Skips any value and returns its raw text.
    std::string_view value() {
        space();
        const std::size_t begin = at_;
        if (at_ >= text_.size()) throw Malformed{};
        const char c = text_[at_];
        if (c == '"') {
            string();
        } else if (c == '{') {
            object([&](std::string_view) { value(); });
        } else if (c == '[') {
            array([&] { value(); });
        } else {
            while (at_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[at_])) && text_[at_] != ',' &&
                   text_[at_] != '}' && text_[at_] != ']')
                ++at_;
            if (at_ == begin) throw Malformed{};
        }
        return text_.substr(begin, at_ - begin);
    }
    template <class F>
    void object(F&& member) {
        expect('{');
        if (next_is('}')) return void(++at_);
        do {
            const std::string_view key = string();
            expect(':');
            member(key);
        } while (next_is(',') && ++at_);
        expect('}');
    }
    template <class F>
    void array(F&& element) {
        expect('[');
        if (next_is(']')) return void(++at_);
        do element();
        while (next_is(',') && ++at_);
        expect(']');
    }

private:
    std::string_view text_;
    std::size_t at_ = 0;
};

// True for a JSON integer literal of [0, 2^64): digits only, no sign, fraction or exponent.
bool unsigned_integer(std::string_view raw) {
    if (raw.empty() || raw.size() > 20) return false;
    std::uint64_t value = 0;
    for (char c : raw) {
        if (c < '0' || c > '9') return false;
        const std::uint64_t digit = static_cast<std::uint64_t>(c - '0');
        if (value > (UINT64_MAX - digit) / 10) return false;
        value = value * 10 + digit;
    }
    return raw.size() == 1 || raw[0] != '0';
}

std::string shown(std::string_view raw) {
    return raw.size() <= 40 ? std::string(raw) : std::string(raw.substr(0, 40)) + "...";
}

}  // namespace

void check_gltf_offsets(std::string_view json, const std::string& source) {
    Walker w(json);
    // Checks the members `keys` of each object in the array that follows.
    const auto elements = [&](const char* array_name, std::initializer_list<std::string_view> keys) {
        std::size_t i = 0;
        w.array([&] {
            if (!w.next_is('{')) return void(w.value());
            w.object([&](std::string_view key) {
                const std::string_view raw = w.value();
                for (std::string_view k : keys)
                    if (key == k && !unsigned_integer(raw))
                        throw GltfError(source, std::string(array_name) + "[" + std::to_string(i) + "]." + std::string(key) +
                                                    ": expected an unsigned integer, got " + shown(raw) +
                                                    " (tinygltf would read it as absent, 0)");
            });
            ++i;
        });
    };
    try {
        w.object([&](std::string_view key) {
            if (key == "bufferViews" && w.next_is('[')) elements("bufferViews", {"byteOffset", "byteStride"});
            else if (key == "accessors" && w.next_is('[')) elements("accessors", {"byteOffset"});
            else w.value();
        });
    } catch (const Malformed&) {
        // Not JSON as far as this walk reads: tinygltf says what is wrong.
    }
}

}  // namespace shadelab
