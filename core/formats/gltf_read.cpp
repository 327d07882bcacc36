// glTF 2.0 materials imported as presets (docs/gltf.md): Shadelab's own back
// exactly from their extras, any other by the inverse mapping, with the file's
// lights and camera (gltf_lights_read.cpp).
#include "core/formats/gltf_io.h"

#include "core/formats/gltf_tinygltf.h"
#include "core/formats/material_mapping.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

namespace shadelab {

namespace fs = std::filesystem;
using namespace gltf_detail;
using tinygltf::Value;

namespace {

std::optional<double> number_member(const Value& object, const char* key) {
    if (!object.IsObject() || !object.Has(key) || !object.Get(key).IsNumber()) return std::nullopt;
    return object.Get(key).GetNumberAsDouble();
}

// `count` numbers of an array member, or nothing when it is missing or malformed.
std::optional<std::vector<double>> numbers_member(const Value& object, const char* key, std::size_t count) {
    if (!object.IsObject() || !object.Has(key)) return std::nullopt;
    const Value& array = object.Get(key);
    if (!array.IsArray() || array.ArrayLen() != count) return std::nullopt;
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i) {
        if (!array.Get(static_cast<int>(i)).IsNumber()) return std::nullopt;
        out.push_back(array.Get(static_cast<int>(i)).GetNumberAsDouble());
    }
    return out;
}

const Value* extension(const tinygltf::Material& material, const char* name) {
    const auto it = material.extensions.find(name);
    return it == material.extensions.end() ? nullptr : &it->second;
}

// The factors a material holds, with glTF's defaults where it says nothing.
PbrFactors read_factors(const tinygltf::Material& material, const std::string& field, std::vector<std::string>& warnings) {
    PbrFactors f;
    const tinygltf::PbrMetallicRoughness& pbr = material.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4) f.base_color = glm::make_vec4(pbr.baseColorFactor.data());
    else warnings.push_back(field + ".pbrMetallicRoughness.baseColorFactor: not 4 numbers, using [1, 1, 1, 1]");
    f.metallic = pbr.metallicFactor;
    f.roughness = pbr.roughnessFactor;
    if (const Value* specular = extension(material, "KHR_materials_specular")) {
        if (auto s = number_member(*specular, "specularFactor")) f.specular = *s;
        if (auto c = numbers_member(*specular, "specularColorFactor", 3)) f.specular_color = glm::make_vec3(c->data());
    }
    if (const Value* ior = extension(material, "KHR_materials_ior"))
        if (auto i = number_member(*ior, "ior")) f.ior = *i;
    // The older specular-glossiness workflow: its diffuse and specular are kd and F0, roughness = 1 - glossiness.
    if (const Value* sg = extension(material, "KHR_materials_pbrSpecularGlossiness")) {
        f.metallic = 0.0;
        f.base_color = {1, 1, 1, 1};
        if (auto d = numbers_member(*sg, "diffuseFactor", 4)) f.base_color = glm::make_vec4(d->data());
        glm::dvec3 specular(1.0);
        if (auto s = numbers_member(*sg, "specularFactor", 3)) specular = glm::make_vec3(s->data());
        f.specular = 1.0;
        f.ior = 1.5;
        f.specular_color = specular / dielectric_f0(1.5);
        f.roughness = 1.0 - number_member(*sg, "glossinessFactor").value_or(1.0);
    }
    const std::pair<const char*, int> textures[] = {
        {"pbrMetallicRoughness.baseColorTexture", pbr.baseColorTexture.index},
        {"pbrMetallicRoughness.metallicRoughnessTexture", pbr.metallicRoughnessTexture.index},
        {"normalTexture", material.normalTexture.index},
        {"occlusionTexture", material.occlusionTexture.index},
        {"emissiveTexture", material.emissiveTexture.index}};
    for (const auto& [name, index] : textures)
        if (index >= 0) warnings.push_back(field + "." + name + ": textures have no Phong equivalent, ignored");
    return f;
}

// ke = emissiveFactor times KHR_materials_emissive_strength's emissiveStrength (docs/gltf.md);
// a factor outside what the validator accepts reads as 0 there.
Color read_emission(const tinygltf::Material& material) {
    if (material.emissiveFactor.size() != 3) return Color(0.0);
    double strength = 1.0;
    if (auto it = material.extensions.find("KHR_materials_emissive_strength"); it != material.extensions.end())
        if (auto s = number_member(it->second, "emissiveStrength"); s && std::isfinite(*s) && *s >= 0) strength = *s;
    Color ke;
    for (int i = 0; i < 3; ++i) {
        const double e = material.emissiveFactor[i] * strength;
        ke[i] = std::isfinite(e) && e > 0 ? e : 0.0;
    }
    return ke;
}

bool close(double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(b)); }

// Whether the file's factors are still those Shadelab wrote for `preset`
// (they are not when another tool edited the material after the export).
bool factors_match(const PbrFactors& file, const Preset& preset) {
    const Scene scene = preset.scene.value_or(Scene{});
    const PbrFactors wrote = phong_to_pbr(preset.material.value_or(Material{}), scene.render.specular_model, file.metallic).value;
    for (int i = 0; i < 3; ++i)
        if (!close(file.base_color[i], wrote.base_color[i]) || !close(file.specular_color[i] * file.specular,
                                                                       wrote.specular_color[i] * wrote.specular))
            return false;
    return close(file.roughness, wrote.roughness);
}

}  // namespace

std::vector<GltfMaterial> parse_gltf_materials(std::string_view bytes, const std::string& source, const fs::path& base_dir) {
    const tinygltf::Model model = load_model(bytes, source, base_dir);
    std::vector<GltfMaterial> materials;
    // The file's lights and camera, read once, for the materials imported by the inverse mapping.
    std::optional<std::optional<Scene>> scene;
    std::vector<std::string> scene_warnings;  // each material with the scene carries them
    for (std::size_t i = 0; i < model.materials.size(); ++i) {
        const tinygltf::Material& m = model.materials[i];
        const std::string field = item("materials", i);
        GltfMaterial out;
        out.name = m.name;
        std::vector<std::string> factor_warnings;
        const PbrFactors factors = read_factors(m, field, factor_warnings);
        // A Shadelab material's extras are the whole preset, marked by the format key "shadelab".
        if (m.extras.IsObject() && m.extras.Has("shadelab")) {
            out.from_shadelab = true;
            try {
                std::vector<std::string> warnings;
                out.preset = parse_preset(m.extras_json_string, source + ": " + field + ".extras", &warnings);
                out.warnings = warnings;
                if (!factors_match(factors, *out.preset))
                    out.warnings.push_back(source + ": " + field +
                                           ": the glTF factors differ from the Shadelab preset in its extras (edited in "
                                           "another tool?); the preset in the extras is used");
            } catch (const PresetError& e) {
                out.preset.reset();
                out.error = e.what();
            }
        } else {
            Mapped<Material> mapped = pbr_to_phong(factors, Scene{}.render.specular_model);
            Preset preset;
            preset.name = m.name.empty() ? "glTF material " + std::to_string(i) : m.name;
            preset.description = "Imported from " + fs::path(source).filename().string() + " (" + field +
                                 ") by the inverse mapping of docs/gltf.md";
            preset.material = mapped.value;
            preset.material->emission = read_emission(m);
            if (!scene) {
                try {
                    scene = read_gltf_scene(model, source, scene_warnings);
                } catch (const GltfError& e) {
                    scene = std::optional<Scene>();
                    scene_warnings.push_back(std::string(e.what()) + " (the file's lights are not imported)");
                }
            }
            out.warnings.insert(out.warnings.end(), scene_warnings.begin(), scene_warnings.end());
            if (*scene) preset.scene = **scene;
            out.preset = preset;
            for (const std::string& w : factor_warnings) out.warnings.push_back(source + ": " + w);
            for (const std::string& w : mapped.warnings) out.warnings.push_back(source + ": " + field + ": " + w);
        }
        materials.push_back(std::move(out));
    }
    return materials;
}

std::vector<GltfMaterial> read_gltf_materials(const fs::path& path) {
    const std::string source = path.string();
    return parse_gltf_materials(read_whole_file(path, source), source, folder_of(path));
}

}  // namespace shadelab
