// The preview's pixels for the view a request asks for (docs/editor.md, "Views"), on
// the render worker's thread. The combined view is Renderer::render and the display
// rule, nothing more; a term view renders its one term with render_terms.
#pragma once

#include "editor/session/render_worker.h"

namespace shadelab::editor {

// Fills result.rgb (sized width x height x 3), display_scale, legend and histogram for
// `request` at width x height. Throws what the renderer throws.
void render_view(Renderer& renderer, const Mesh& mesh, const RenderRequest& request, int width, int height,
                 RenderResult& result);

}  // namespace shadelab::editor
