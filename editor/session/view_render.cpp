#include "editor/session/view_render.h"

#include "core/render/display.h"
#include "core/render/renderer.h"
#include "core/render/terms.h"

#include <algorithm>

namespace shadelab::editor {

namespace {

Image as_image(const TermImage& term, int width, int height) {
    Image image(width, height);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = glm::vec3(term.pixels[3 * i], term.pixels[3 * i + 1], term.pixels[3 * i + 2]);
    return image;
}

// One side of a view that is not the combined image: kept until both sides are
// rendered, since the legend's range spans both.
struct Side {
    int x0 = 0, x1 = 0;
    Image radiance;     // overflow view
    TermRender terms;   // term views
};

}  // namespace

void render_view(Renderer& renderer, const Mesh& mesh, const RenderRequest& request, int width, int height,
                 RenderResult& result) {
    const int sides = request.compare ? 2 : 1;
    const int split_x = request.compare ? std::clamp(int(request.split * width + 0.5f), 0, width) : width;
    const ViewSpec view = fit_view(request.view, request.model.scene.lights.size());
    std::optional<Histogram> histogram;
    if (request.histogram) histogram.emplace();

    std::vector<Side> kept;
    float largest = 0.0f;
    for (int side = 0; side < sides; ++side) {
        const Model& model = side == 0 ? request.model : *request.compare;
        Scene sized = model.scene;
        sized.render.width = width;
        sized.render.height = height;
        const int x0 = side == 0 ? 0 : split_x, x1 = side == 0 ? split_x : width;
        if (view.kind == ViewKind::combined) {
            const Image& radiance = renderer.render(model.material, sized, mesh);
            result.display_scale[side] = write_display_bytes(radiance, sized.render.overflow, x0, x1, result.rgb,
                                                             sized.render.color_space);
            if (histogram) histogram->add(radiance, x0, x1);
            continue;
        }
        Side s;
        s.x0 = x0;
        s.x1 = x1;
        if (view.kind == ViewKind::overflow) {
            s.radiance = renderer.render(model.material, sized, mesh);
            result.display_scale[side] = overflow_scale(s.radiance, sized.render.overflow);
            largest = std::max(largest, largest_excess(s.radiance));
            if (histogram) histogram->add(s.radiance, x0, x1);
        } else {
            s.terms = render_terms(renderer, model.material, sized, mesh, TermRequest{{view.term}});
            result.display_scale[side] = overflow_scale(s.terms.combined, sized.render.overflow);
            const TermImage& term = s.terms.terms.front();
            if (term.channels == 1) largest = std::max(largest, largest_value(term));
            if (histogram) histogram->add(colour_view(view) ? as_image(term, width, height) : s.terms.combined, x0, x1);
        }
        kept.push_back(std::move(s));
    }
    if (view.kind != ViewKind::combined) {
        result.legend = view_legend(view, request.model.scene.render.specular_model, largest);
        for (std::size_t side = 0; side < kept.size(); ++side) {
            const Side& s = kept[side];
            if (view.kind == ViewKind::overflow)
                write_overflow_bytes(s.radiance, *result.legend, s.x0, s.x1, result.rgb);
            else
                write_term_bytes(s.terms.terms.front(), s.terms.covered, width, result.display_scale[side], result.legend, s.x0,
                                 s.x1, result.rgb, (side == 0 ? request.model : *request.compare).scene.render.color_space);
        }
    }
    result.histogram = std::move(histogram);
    result.request.view = view;  // what was shown
}

}  // namespace shadelab::editor
