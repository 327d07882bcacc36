#include "editor/cli/render_options.h"

#include "core/model/enum_names.h"
#include "core/model/model.h"
#include "core/render/memory_budget.h"
#include "editor/cli/conventions.h"

namespace shadelab::cli {

namespace {

template <class E>
std::vector<std::string> enum_names() {
    std::vector<std::string> names;
    for (const auto& [value, name] : EnumNames<E>::table) names.emplace_back(name);
    return names;
}

template <class E>
std::string enum_list() {
    std::string list;
    for (const std::string& name : enum_names<E>()) list += (list.empty() ? "" : "|") + name;
    return list;
}

constexpr const char* kFooter = R"(
Outputs:
  -o FILE            one preset to one image; the format follows the extension
                     (.png .jpg .tif .exr .hdr ... anything OpenImageIO writes;
                     .exr and .hdr get the unclamped radiance)
  -o TEMPLATE        many presets: placeholders {name} (file stem), {preset}
                     (preset name), {index}, {frame}, {shading},
                     {specular_model}, {viewer}, {overflow}, {mesh}, {width},
                     {height}, {aov} (--aov's term, or combined); the result
                     never leaves the template's folder
  --out-dir DIR      outputs go into DIR, named by -o (default {name}.png);
                     DIR and a template's folders are created
  -o -               the image on standard output (--format picks the format)
  an input of -      reads the preset from standard input
  an input that is not a file is a library name (shadelab preset list)

Examples:
  shadelab render gold -o gold.png
  shadelab render presets/ --out-dir thumbs/ --size 256
  shadelab render presets/*.json -o "thumbs/{name}_{shading}.png" --shading gouraud
  shadelab render gold -o gold.exr --set 'scene.lights[0].diffuse=[4,4,4]'
  shadelab render gold -o - --set material.shininess=100 > gold.png
  cat gold.json | shadelab render - -o gold.tif --bits 16
  shadelab render presets/*.json --contact-sheet sheet.png --columns 6 --size 128
  shadelab render gold -o compare.png --compare shading=flat,gouraud,phong
  shadelab render gold -o "spin/{name}_{frame}.png" --turntable 36
  shadelab render gold -o gold.exr --aov ambient,diffuse,specular,emission
  shadelab render gold -o "terms/gold_{aov}.png" --aov diffuse,specular,n_dot_l0
  shadelab render presets/*.json --out-dir thumbs --shard 2/8 --json
  shadelab render gold -o /dev/null --repeat 50 --stats

Exit codes: 0 every output written, 2 bad usage or bad input (one line per bad
file, naming the file and the field), 1 any other failure. docs/cli.md has more.
)";

}  // namespace

void add_render_options(CLI::App& c, RenderRequest& r) {
    c.footer(kFooter);
    c.add_option("INPUT", r.inputs,
                 "Preset files, folders of presets (searched for *.json), library names (gold), or - for standard input")
        ->required();
    c.add_option("-o,--output", r.output, "The output file, a name template, or - for standard output");
    c.add_option("--out-dir", r.out_dir, "The folder outputs are written into (created if missing)");
    c.add_option("--scene", r.scene, "Render with the scene (lights, camera, mesh, settings) of this preset (a file or a library name)");
    c.add_option("--mesh", r.mesh, "The mesh: " + enum_list<MeshShape>())->check(CLI::IsMember(enum_names<MeshShape>()));
    c.add_option("--size", r.size, "Image width and height in pixels")->check(CLI::Range(1, kMaxImageSide));
    c.add_option("--width", r.width, "Image width in pixels")->check(CLI::Range(1, kMaxImageSide));
    c.add_option("--height", r.height, "Image height in pixels")->check(CLI::Range(1, kMaxImageSide));
    c.add_option("--shading", r.shading, enum_list<Shading>())->check(CLI::IsMember(enum_names<Shading>()));
    c.add_option("--specular-model", r.specular_model, enum_list<SpecularModel>())
        ->check(CLI::IsMember(enum_names<SpecularModel>()));
    c.add_option("--viewer", r.viewer, enum_list<Viewer>())->check(CLI::IsMember(enum_names<Viewer>()));
    c.add_option("--overflow", r.overflow, enum_list<Overflow>())->check(CLI::IsMember(enum_names<Overflow>()));
    c.add_option("--set", r.sets,
                 "PATH=VALUE: change any preset field, typed and checked like the file "
                 "(material.shininess=100, 'scene.lights[0].position=[1,2,3]'); repeatable, applied in order")
        ->take_all()
        ->allow_extra_args(false);
    c.add_option("--bits", r.bits, "8 or 16 bits per channel for PNG and TIFF")->check(CLI::IsMember({8, 16}));
    c.add_option("--format", r.format, "The image format of - outputs, by extension (png, exr, tif, ...)");
    c.add_option("-j,--jobs", r.jobs, "Render this many images at once (default: one per core)")
        ->check(CLI::Range(0u, 1024u));
    c.add_flag("--json", r.json, "Print one JSON object per output on standard output");
    add_verbosity_flags(c, r.quiet, r.verbose);
    c.add_option("--shard", r.shard, "K/N: render only the K-th of N equal slices of the inputs (K from 1)");
    c.add_option("--repeat", r.repeat, "Render each image N times (for timing); the file is written once")
        ->check(CLI::Range(1, 100000));
    c.add_flag("--stats", r.stats, "Print {\"median_ms\", \"triangles\", \"pixels\"} as one JSON line per image");
    c.add_option("--contact-sheet", r.contact_sheet, "Also lay every output out in one labelled grid image");
    c.add_option("--columns", r.columns, "Columns of the contact sheet (default: about square)")->check(CLI::Range(1, 1000));
    c.add_option("--compare", r.compare,
                 "FIELD=A,B,...: render each variant side by side, labelled (shading=flat,gouraud,phong; "
                 "specular_model=phong,blinn-phong; any field path)");
    c.add_option("--max-memory", r.max_memory,
                 "The most memory one image's render may need, e.g. 4G or 512M (default 8G); a larger one is refused")
        ->check([](const std::string& text) {
            return parse_byte_size(text) ? std::string() : "expected a size such as 4G, 512M or 100000K, got " + text;
        });
    c.add_option("--aov", r.aov,
                 "TERMS: also write the equation's terms as images, e.g. ambient,diffuse,specular,emission "
                 "(also global_ambient, normal, light<i>, n_dot_l<i>, spec_cos<i>, f_att<i>, spot<i>): one multi-channel "
                 ".exr, or one file per term where -o holds {aov}");
    c.add_option("--turntable", r.turntable, "Render N frames orbiting the camera around its target, numbered {frame}")
        ->check(CLI::Range(1, 100000));
}

}  // namespace shadelab::cli
