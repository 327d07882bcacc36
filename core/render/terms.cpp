#include "core/render/terms.h"

#include "core/render/renderer.h"
#include "core/render/term_shading.h"
#include "core/render/thread_pool.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

namespace shadelab {

namespace {

struct TermNameEntry {
    TermKind kind;
    const char* name;
    bool per_light;
};
constexpr TermNameEntry kTermNames[] = {
    {TermKind::emission, "emission", false},  {TermKind::ambient, "ambient", false},
    {TermKind::diffuse, "diffuse", false},    {TermKind::specular, "specular", false},
    {TermKind::global_ambient, "global_ambient", false}, {TermKind::normal, "normal", false},
    {TermKind::light, "light", true},         {TermKind::n_dot_l, "n_dot_l", true},
    {TermKind::spec_cos, "spec_cos", true},   {TermKind::f_att, "f_att", true},
    {TermKind::spot, "spot", true},
};

const TermNameEntry& entry(TermKind kind) {
    for (const TermNameEntry& e : kTermNames)
        if (e.kind == kind) return e;
    return kTermNames[0];
}

void put3(float* out, glm::vec3 v) { out[0] = v.x, out[1] = v.y, out[2] = v.z; }

TermLayout make_layout(const Scene& scene, const TermRequest& request) {
    // Scene light i is ShadingContext light context_index[i] (prepare_shading keeps the enabled ones).
    std::vector<int> context_index;
    int enabled = 0;
    for (const Light& light : scene.lights) context_index.push_back(light.enabled ? enabled++ : -1);
    TermLayout layout;
    for (const TermSpec& spec : request.terms) {
        TermLayout::Item item;
        item.spec = spec;
        item.channels = term_channels(spec.kind);
        if (entry(spec.kind).per_light) {
            if (spec.light >= scene.lights.size())
                throw TermRequestError("term " + term_name(spec) + ": the scene has " + std::to_string(scene.lights.size()) +
                                       " light" + (scene.lights.size() == 1 ? "" : "s"));
            item.light = context_index[spec.light];
        }
        item.offset = layout.floats;
        layout.floats += item.channels;
        layout.items.push_back(item);
    }
    return layout;
}

}  // namespace

int term_channels(TermKind kind) {
    switch (kind) {
    case TermKind::n_dot_l:
    case TermKind::spec_cos:
    case TermKind::f_att:
    case TermKind::spot: return 1;
    default: return 3;
    }
}

std::string term_name(const TermSpec& spec) {
    const TermNameEntry& e = entry(spec.kind);
    return e.per_light ? e.name + std::to_string(spec.light) : std::string(e.name);
}

std::optional<TermSpec> parse_term(std::string_view name) {
    for (const TermNameEntry& e : kTermNames) {
        const std::string_view prefix(e.name);
        if (!e.per_light) {
            if (name == prefix) return TermSpec{e.kind, 0};
            continue;
        }
        if (name.size() <= prefix.size() || name.substr(0, prefix.size()) != prefix) continue;
        const std::string_view digits = name.substr(prefix.size());
        if (digits.size() > 6 || (digits.size() > 1 && digits[0] == '0')) continue;
        std::size_t light = 0;
        bool ok = true;
        for (char c : digits) {
            if (c < '0' || c > '9') ok = false;
            light = light * 10 + std::size_t(c - '0');
        }
        if (ok) return TermSpec{e.kind, light};
    }
    return std::nullopt;
}

void evaluate_terms(const ShadingContext& ctx, const TermLayout& layout, glm::vec3 p, glm::vec3 n, float* out) {
    const glm::vec3 v = view_direction(ctx, p);
    // docs/model.md, "The terms as images": ambient = La ka + sum of f_att spot La,i ka;
    // diffuse and specular the sums of the lights' terms, in the lights' order.
    glm::vec3 ambient = ctx.ambient, diffuse(0.0f), specular(0.0f);
    LightTerms terms[64];
    const std::size_t kept = std::min<std::size_t>(ctx.lights.size(), 64);
    for (std::size_t i = 0; i < ctx.lights.size(); ++i) {
        const LightTerms t = light_terms(ctx, ctx.lights[i], p, n, v);
        ambient += t.ambient;
        diffuse += t.diffuse;
        specular += t.specular;
        if (i < kept) terms[i] = t;
    }
    put3(out + TermLayout::kEmission, ctx.emission);
    put3(out + TermLayout::kAmbient, ambient);
    put3(out + TermLayout::kDiffuse, diffuse);
    put3(out + TermLayout::kSpecular, specular);
    for (const TermLayout::Item& item : layout.items) {
        float* const o = out + item.offset;
        LightTerms t;  // a disabled light's: zero terms
        t.f_att = t.spot = 0.0f;
        if (item.light >= 0)
            t = std::size_t(item.light) < kept ? terms[item.light] : light_terms(ctx, ctx.lights[item.light], p, n, v);
        switch (item.spec.kind) {
        case TermKind::emission: put3(o, ctx.emission); break;
        case TermKind::ambient: put3(o, ambient); break;
        case TermKind::diffuse: put3(o, diffuse); break;
        case TermKind::specular: put3(o, specular); break;
        case TermKind::global_ambient: put3(o, ctx.ambient); break;
        case TermKind::light: put3(o, t.ambient + t.diffuse + t.specular); break;
        case TermKind::n_dot_l: o[0] = t.n_dot_l; break;
        case TermKind::spec_cos: o[0] = t.spec_cos; break;
        case TermKind::f_att: o[0] = t.f_att; break;
        case TermKind::spot: o[0] = t.spot; break;
        case TermKind::normal: put3(o, n); break;
        }
    }
}

namespace {

// The unit normal from an interpolated one (a normal image's channels after Gouraud's interpolation).
glm::vec3 unit(glm::vec3 n) {
    const float len2 = glm::dot(n, n);
    return len2 > 0.0f && len2 <= FLT_MAX ? n / std::sqrt(len2) : n;
}

// Pixel k's point floats into `point` (layout.floats), from the visibility results.
template <Shading S>
void shade_pixel(const ShadingContext& ctx, const TermLayout& layout, const TermShading<S>& model, const Mesh& mesh,
                 const float* visible, float depth, bool perspective, float* point) {
    const std::size_t stride = std::size_t(layout.floats);
    if constexpr (S == Shading::phong) {
        // As PhongShading::fragment and the batch: P divided by 1/w, N renormalised.
        const float to_world = perspective ? 1.0f / depth : 1.0f;
        const glm::vec3 p(visible[0] * to_world, visible[1] * to_world, visible[2] * to_world);
        evaluate_terms(ctx, layout, p, unit(glm::vec3(visible[3], visible[4], visible[5])), point);
    } else if constexpr (S == Shading::flat) {
        const std::size_t t = std::size_t(visible[0]) + (std::size_t(visible[1]) << 12);
        std::copy_n(&model.values[t * stride], stride, point);
    } else {
        // Each term interpolated on its own: sum of b_k x_k over the source triangle's vertices.
        const float scale = perspective ? 1.0f / depth : 1.0f;
        const float b0 = visible[0] * scale, b1 = visible[1] * scale, b2 = visible[2] * scale;
        const std::size_t t = std::size_t(visible[3]) + (std::size_t(visible[4]) << 12);
        const std::size_t base = visible[5] > 0.5f ? mesh.positions.size() * stride : 0;
        const std::uint32_t* index = &mesh.indices[3 * t];
        const float* x0 = &model.values[base + index[0] * stride];
        const float* x1 = &model.values[base + index[1] * stride];
        const float* x2 = &model.values[base + index[2] * stride];
        for (std::size_t j = 0; j < stride; ++j) point[j] = b0 * x0[j] + b1 * x1[j] + b2 * x2[j];
        for (const TermLayout::Item& item : layout.items)
            if (item.spec.kind == TermKind::normal) {
                const glm::vec3 n = unit(glm::vec3(point[item.offset], point[item.offset + 1], point[item.offset + 2]));
                put3(point + item.offset, n);
            }
    }
}

template <Shading S>
void render_terms_with(Renderer& renderer, const Material& material, const Scene& scene, const Mesh& mesh,
                       const ShadingContext& ctx, const TermLayout& layout, TermRender& out) {
    const std::size_t pixels = std::size_t(out.width) * out.height;
    std::vector<float> visible(pixels * Varyings::kMax);
    TermShading<S> model;
    model.layout = &layout;
    model.visible = visible.data();
    renderer.render_visible(material, scene, mesh, model);
    const std::vector<float>& depth = renderer.depth();
    const glm::vec3 background(scene.render.background);
    // The terms of each row of pixels, the rows on the renderer's threads.
    const std::size_t width = std::size_t(out.width);
    auto shade_row = [&](std::size_t row) {
        std::vector<float> point(std::size_t(layout.floats));
        for (std::size_t k = row * width; k < (row + 1) * width; ++k) {
            if (!(depth[k] > 0.0f)) {
                out.combined.pixels[k] = background;
                continue;
            }
            out.covered[k] = 1;
            shade_pixel<S>(ctx, layout, model, mesh, &visible[k * Varyings::kMax], depth[k], scene.render.perspective_correct,
                           point.data());
            const float* e = &point[TermLayout::kEmission];
            const float* a = &point[TermLayout::kAmbient];
            const float* d = &point[TermLayout::kDiffuse];
            const float* s = &point[TermLayout::kSpecular];
            // The combined image's one order (docs/model.md): ((emission + ambient) + diffuse) + specular.
            glm::vec3 sum;
            for (int c = 0; c < 3; ++c) sum[c] = ((e[c] + a[c]) + d[c]) + s[c];
            out.combined.pixels[k] = sum;
            for (std::size_t i = 0; i < layout.items.size(); ++i) {
                const TermLayout::Item& item = layout.items[i];
                const TermKind kind = item.spec.kind;
                // The four summed terms are the very floats the sum above used.
                const int offset = kind == TermKind::emission   ? TermLayout::kEmission
                                   : kind == TermKind::ambient  ? TermLayout::kAmbient
                                   : kind == TermKind::diffuse  ? TermLayout::kDiffuse
                                   : kind == TermKind::specular ? TermLayout::kSpecular
                                                                : item.offset;
                std::copy_n(&point[std::size_t(offset)], item.channels, &out.terms[i].pixels[k * std::size_t(item.channels)]);
            }
        }
    };
    const std::size_t rows = std::size_t(out.height);
    if (ThreadPool* pool = renderer.pool()) pool->parallel_for(rows, shade_row);
    else
        for (std::size_t row = 0; row < rows; ++row) shade_row(row);
}

}  // namespace

TermRender render_terms(Renderer& renderer, const Material& material, const Scene& scene, const Mesh& mesh,
                        const TermRequest& request) {
    const TermLayout layout = make_layout(scene, request);
    TermRender out;
    out.width = scene.render.width;
    out.height = scene.render.height;
    const std::size_t pixels = std::size_t(out.width) * out.height;
    out.combined = Image(out.width, out.height);
    out.covered.assign(pixels, 0);
    for (const TermLayout::Item& item : layout.items) {
        TermImage image;
        image.spec = item.spec;
        image.name = term_name(item.spec);
        image.channels = item.channels;
        image.pixels.assign(pixels * std::size_t(item.channels), 0.0f);
        out.terms.push_back(std::move(image));
    }
    const ShadingContext ctx = prepare_shading(material, scene);
    switch (scene.render.shading) {
    case Shading::flat: render_terms_with<Shading::flat>(renderer, material, scene, mesh, ctx, layout, out); break;
    case Shading::gouraud: render_terms_with<Shading::gouraud>(renderer, material, scene, mesh, ctx, layout, out); break;
    case Shading::phong: render_terms_with<Shading::phong>(renderer, material, scene, mesh, ctx, layout, out); break;
    }
    return out;
}

}  // namespace shadelab
