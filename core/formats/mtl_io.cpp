// Wavefront MTL read with tinyobjloader (the only file that includes it) and written by hand.
#include "core/formats/mtl_io.h"

#include "core/formats/bounded_read.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace shadelab {

namespace {

// tinyobjloader sums digits times powers of ten, which can land a few units in
// the last place off the correctly rounded double ("0.24725" reads as
// 0.24725000000000003). Snap a value back to the shortest decimal of up to 15
// significant digits that lies within 4 ulps of it: exactly the number written,
// for every value written with up to 15 digits. Longer ones stay as read.
double snap_to_written_decimal(double x) {
    if (!std::isfinite(x) || x == 0) return x;
    const double ulp = std::nextafter(std::fabs(x), INFINITY) - std::fabs(x);
    for (int digits = 1; digits <= 15; ++digits) {
        char text[40];
        std::snprintf(text, sizeof text, "%.*g", digits, x);
        const double y = std::strtod(text, nullptr);
        if (std::fabs(y - x) <= 4 * ulp) return y;
    }
    return x;
}

std::string number_text(double x) {
    if (x == 0) return "0";
    char buffer[32];
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, x);
    return error == std::errc() ? std::string(buffer, end) : std::to_string(x);
}

// A colour from the file into [0,1], with a warning for each channel changed.
Color read_color(const double (&rgb)[3], const char* key, const std::string& where, std::vector<std::string>& warnings) {
    Color c;
    for (int i = 0; i < 3; ++i) {
        const double x = snap_to_written_decimal(rgb[i]);
        c[i] = std::isfinite(x) ? std::clamp(x, 0.0, 1.0) : 0.0;
        if (c[i] != x)
            warnings.push_back(where + std::string(key) + "[" + std::to_string(i) + "] " + number_text(x) +
                               " is outside [0,1]; using " + number_text(c[i]));
    }
    return c;
}

// The display names a file keeps in "# name: ..." comments, by the newmtl
// name that follows each (format_mtl writes them where the two differ).
std::map<std::string, std::string> display_names(std::string_view text) {
    constexpr std::string_view kNameComment = "# name: ", kNewmtl = "newmtl ";
    std::map<std::string, std::string> names;
    std::string pending;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        start = end + 1;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (line.starts_with(kNameComment)) {
            pending = std::string(line.substr(kNameComment.size()));
        } else if (line.starts_with(kNewmtl)) {
            const std::string name(line.substr(kNewmtl.size()));
            if (!pending.empty() && mtl_name(pending) == name) names[name] = pending;
            pending.clear();
        } else if (!line.starts_with("#")) {
            pending.clear();
        }
    }
    return names;
}

// Ke, the emission: each channel >= 0, with no upper bound (docs/model.md).
Color read_emission(const double (&rgb)[3], const std::string& where, std::vector<std::string>& warnings) {
    Color c;
    for (int i = 0; i < 3; ++i) {
        const double x = snap_to_written_decimal(rgb[i]);
        c[i] = std::isfinite(x) && x > 0.0 ? x : 0.0;
        if (c[i] != x)
            warnings.push_back(where + "Ke[" + std::to_string(i) + "] " + number_text(x) + " is not >= 0; using 0");
    }
    return c;
}

}  // namespace

std::string mtl_name(const std::string& name) {
    if (name.empty()) return "material";
    std::string out = name;
    // Readers split a newmtl line on blanks (tinyobjloader keeps the rest of
    // the line, others the first word): one word that both read the same.
    for (char& c : out)
        if (static_cast<unsigned char>(c) <= 0x20 || c == 0x7f) c = '_';
    return out;
}

std::vector<Preset> parse_mtl(std::string_view text, const std::string& source, std::vector<std::string>* warnings) {
    std::istringstream in{std::string(text)};
    std::map<std::string, int> names;
    std::vector<tinyobj::material_t> materials;
    std::string warning, error;
    tinyobj::LoadMtl(&names, &materials, &in, &warning, &error);
    if (!error.empty()) throw MtlError(source + ": " + error);
    // tinyobjloader always hands back the material it was filling at the end of
    // the text, named or not; one without a name had no newmtl line.
    std::erase_if(materials, [](const tinyobj::material_t& m) { return m.name.empty(); });
    if (materials.empty()) throw MtlError(source + ": no material (no \"newmtl NAME\" line) in the file");

    const std::map<std::string, std::string> shown_names = display_names(text);
    std::vector<std::string> notes;
    std::vector<Preset> presets;
    for (const tinyobj::material_t& m : materials) {
        const std::string where = source + ": " + m.name + ": ";
        Preset preset;
        const auto display = shown_names.find(m.name);
        preset.name = display == shown_names.end() ? m.name : display->second;
        preset.description = "Imported from " + std::filesystem::path(source).filename().string() + " (newmtl " + m.name + ").";
        Material material;
        material.ka = read_color(m.ambient, "Ka", where, notes);
        material.kd = read_color(m.diffuse, "Kd", where, notes);
        material.ks = read_color(m.specular, "Ks", where, notes);
        material.emission = read_emission(m.emission, where, notes);
        material.shininess = snap_to_written_decimal(m.shininess);
        // Ns is n itself. Ns 0 (common in exporters) is no valid exponent; a tiny one looks the same.
        if (!(material.shininess > 0) || !std::isfinite(material.shininess)) {
            notes.push_back(where + "Ns " + number_text(m.shininess) + " is not an exponent > 0; using 0.000001 (spec = x^0.000001, about 1)");
            material.shininess = 1e-6;
        } else if (material.shininess > 1e6) {
            notes.push_back(where + "Ns " + number_text(material.shininess) + " is above 1000000; using 1000000");
            material.shininess = 1e6;
        }
        if (m.illum == 1 && material.ks != Color(0.0)) {
            notes.push_back(where + "illum 1 (no specular highlight): Ks is ignored, ks = 0");
            material.ks = Color(0.0);
        } else if (m.illum >= 3) {
            notes.push_back(where + "illum " + std::to_string(m.illum) +
                            ": reflection, refraction and transparency are not part of this model; imported as illum 2");
        }
        if (m.dissolve < 1.0) notes.push_back(where + "d (dissolve) " + number_text(snap_to_written_decimal(m.dissolve)) + ": transparency is not part of this model; ignored");
        if (!m.diffuse_texname.empty() || !m.ambient_texname.empty() || !m.specular_texname.empty() ||
            !m.specular_highlight_texname.empty() || !m.bump_texname.empty())
            notes.push_back(where + "texture maps are not part of this model; ignored");
        preset.material = material;
        presets.push_back(std::move(preset));
    }
    if (warnings) warnings->insert(warnings->end(), notes.begin(), notes.end());
    return presets;
}

std::vector<Preset> load_mtl(const std::filesystem::path& path, std::vector<std::string>* warnings) {
    std::string text;
    try {
        text = read_bounded(path, kMtlRead);
    } catch (const BoundedReadError& e) {
        throw MtlError(e.what());
    }
    return parse_mtl(text, path.string(), warnings);
}

std::string format_mtl(const std::string& name, const Material& material, const std::string& comment) {
    const auto rgb = [](const Color& c) { return number_text(c.r) + " " + number_text(c.g) + " " + number_text(c.b); };
    std::string out = "# Wavefront MTL written by Shadelab " SHADELAB_VERSION "\n";
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);) out += "# " + line + "\n";
    const std::string word = mtl_name(name);
    // The name as shown, where the newmtl word differs: parse_mtl restores it.
    // A name of several lines is kept as one comment line.
    if (!name.empty() && word != name) {
        std::string shown = name;
        for (char& c : shown)
            if (c == '\n' || c == '\r') c = ' ';
        if (mtl_name(shown) == word) out += "# name: " + shown + "\n";
    }
    out += "newmtl " + word + "\n";
    out += "Ka " + rgb(material.ka) + "\n";
    out += "Kd " + rgb(material.kd) + "\n";
    out += "Ks " + rgb(material.ks) + "\n";
    out += "Ns " + number_text(material.shininess) + "\n";
    // Ke only when there is emission, so that a material without keeps its former file.
    if (material.emission != Color(0.0)) out += "Ke " + rgb(material.emission) + "\n";
    // illum 1: colour and ambient, no highlight; illum 2: highlight on.
    out += std::string("illum ") + (material.ks == Color(0.0) ? "1" : "2") + "\n";
    return out;
}

}  // namespace shadelab
