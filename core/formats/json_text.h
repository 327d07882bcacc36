// One line of machine-readable output (--json, --stats): a JSON object built
// field by field and written by the JSON library, so that it is always valid
// UTF-8 JSON. Text that is not valid UTF-8 (a file name is bytes) is written
// with U+FFFD for each invalid sequence, and a text field then gets a sibling
// "<key>_bytes" holding its exact bytes in lower-case hex (docs/cli.md).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shadelab {

class JsonLine {
public:
    JsonLine& text(std::string_view key, std::string_view value);
    // A text field, or null when `value` is empty.
    JsonLine& text_or_null(std::string_view key, std::string_view value);
    JsonLine& texts(std::string_view key, const std::vector<std::string>& values);
    JsonLine& integer(std::string_view key, long long value);
    // Rounded to `decimals` places.
    JsonLine& number(std::string_view key, double value, int decimals);
    JsonLine& boolean(std::string_view key, bool value);

    // The object on one line, keys in the order they were added, ending in "\n".
    std::string str() const;

private:
    enum class Kind { text, null, texts, integer, number, boolean };
    struct Field {
        std::string key;
        Kind kind = Kind::null;
        std::string text;
        std::vector<std::string> texts;
        long long integer = 0;
        double number = 0.0;
        bool boolean = false;
    };
    Field& add(std::string_view key, Kind kind);
    std::vector<Field> fields_;
};

// True when `text` is valid UTF-8 (no overlong forms, surrogates or values past U+10FFFF).
bool is_valid_utf8(std::string_view text);

}  // namespace shadelab
