// --screenshot and its test hooks (--dump-preview, --dump-layout): written
// once the frames asked for are drawn and the preview's final image is shown.
#include "editor/editor.h"

#include "core/formats/image_io.h"
#include "core/render/display.h"

#include <algorithm>
#include <fstream>

namespace shadelab::editor {

void Editor::after_render(int framebuffer_width, int framebuffer_height) {
    if (options_.screenshot.empty() || loop_.screenshot_done) return;
    // The screenshot waits for the frames asked for and for the final image.
    const bool timed_out = std::chrono::steady_clock::now() - loop_.start > std::chrono::seconds(60);
    const std::optional<RenderResult>& shown = view_.shown;
    const bool final = shown && !shown->coarse && !view_.worker->busy() && view_.shown_serial == view_.worker->submit_count();
    if (!timed_out && (loop_.frames_drawn < std::max(1, options_.frames) || !final)) return;
    loop_.screenshot_done = true;
    loop_.exit = true;
    Log& log = session_.log();
    try {
        ImageWriteOptions screen;
        write_image(options_.screenshot,
                    image_from_display_bytes(read_framebuffer(framebuffer_width, framebuffer_height), framebuffer_width,
                                             framebuffer_height),
                    screen);
        if (const PreviewTexture* texture = view_.texture.get(); !options_.dump_preview.empty() && texture) {
            write_image(options_.dump_preview,
                        image_from_display_bytes(texture->read_back(), texture->image_width(), texture->image_height()));
        }
        if (!options_.dump_layout.empty()) {
            std::ofstream out(options_.dump_layout);
            const ui::PreviewState& preview = panels_.preview;
            if (shown) {
                out << "preview_image " << preview.image_min.x << " " << preview.image_min.y << " " << preview.image_max.x << " "
                    << preview.image_max.y << "\n";
            }
            for (const ui::WidgetRect& r : panels_.layout)
                out << r.label << "\t" << r.min.x << " " << r.min.y << " " << r.max.x << " " << r.max.y << "\n";
        }
    } catch (const std::exception& e) {
        log.error(std::string("screenshot failed: ") + e.what());
        loop_.exit_code = 1;
    }
    if (timed_out) {
        log.error("screenshot: the preview did not finish within 60 s");
        loop_.exit_code = 1;
    }
}

}  // namespace shadelab::editor
