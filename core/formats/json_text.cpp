#include "core/formats/json_text.h"

#include "core/formats/preset_io_json.h"  // nlohmann/json's one door

#include <cmath>

namespace shadelab {

namespace {

std::string hex_bytes(std::string_view text) {
    static const char* digits = "0123456789abcdef";
    std::string hex;
    for (unsigned char c : text) {
        hex += digits[c >> 4];
        hex += digits[c & 15];
    }
    return hex;
}

}  // namespace

bool is_valid_utf8(std::string_view text) {
    try {
        (void)nlohmann::json(std::string(text)).dump();  // strict: throws on the first invalid byte
        return true;
    } catch (const nlohmann::json::type_error&) {
        return false;
    }
}

JsonLine::Field& JsonLine::add(std::string_view key, Kind kind) {
    Field& field = fields_.emplace_back();
    field.key = key;
    field.kind = kind;
    return field;
}

JsonLine& JsonLine::text(std::string_view key, std::string_view value) {
    add(key, Kind::text).text = value;
    return *this;
}

JsonLine& JsonLine::text_or_null(std::string_view key, std::string_view value) {
    if (value.empty()) add(key, Kind::null);
    else text(key, value);
    return *this;
}

JsonLine& JsonLine::texts(std::string_view key, const std::vector<std::string>& values) {
    add(key, Kind::texts).texts = values;
    return *this;
}

JsonLine& JsonLine::integer(std::string_view key, long long value) {
    add(key, Kind::integer).integer = value;
    return *this;
}

JsonLine& JsonLine::number(std::string_view key, double value, int decimals) {
    const double scale = std::pow(10.0, decimals);
    add(key, Kind::number).number = std::round(value * scale) / scale;
    return *this;
}

JsonLine& JsonLine::boolean(std::string_view key, bool value) {
    add(key, Kind::boolean).boolean = value;
    return *this;
}

std::string JsonLine::str() const {
    nlohmann::ordered_json object = nlohmann::ordered_json::object();
    for (const Field& f : fields_) {
        switch (f.kind) {
            case Kind::text:
                object[f.key] = f.text;
                if (!is_valid_utf8(f.text)) object[f.key + "_bytes"] = hex_bytes(f.text);
                break;
            case Kind::null: object[f.key] = nullptr; break;
            case Kind::texts: object[f.key] = f.texts; break;
            case Kind::integer: object[f.key] = f.integer; break;
            case Kind::number: object[f.key] = f.number; break;
            case Kind::boolean: object[f.key] = f.boolean; break;
        }
    }
    // Invalid UTF-8 left in a value becomes U+FFFD; its exact bytes are in "<key>_bytes".
    return object.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace shadelab
