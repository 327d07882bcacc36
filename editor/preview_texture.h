// The preview's OpenGL texture: the CPU render uploaded with glTexSubImage2D.
// The texture is as large as the full-resolution image; a coarse image fills
// its top-left corner and the preview shows only that part.
#pragma once

#include <cstdint>
#include <vector>

namespace shadelab::editor {

class PreviewTexture {
public:
    PreviewTexture() = default;
    ~PreviewTexture();
    PreviewTexture(const PreviewTexture&) = delete;
    PreviewTexture& operator=(const PreviewTexture&) = delete;

    // Uploads `rgb` (3 bytes per pixel, rows from the top) of width x height;
    // the texture is (re)allocated to full_width x full_height when it differs.
    void upload(const std::uint8_t* rgb, int width, int height, int full_width, int full_height);

    unsigned id() const { return texture_; }
    int texture_width() const { return texture_width_; }
    int texture_height() const { return texture_height_; }
    int image_width() const { return image_width_; }
    int image_height() const { return image_height_; }

    // The texture's current image read back from the GPU (tests: the pixels
    // the user sees are the renderer's).
    std::vector<std::uint8_t> read_back() const;

private:
    unsigned texture_ = 0;
    int texture_width_ = 0, texture_height_ = 0;
    int image_width_ = 0, image_height_ = 0;
};

// A small RGB texture of its own (preset thumbnails); 0 when it cannot be made.
unsigned make_texture(const std::uint8_t* rgb, int width, int height, unsigned reuse = 0);
void delete_texture(unsigned texture);

// The window's back buffer (before the swap) as RGB rows from the top.
std::vector<std::uint8_t> read_framebuffer(int width, int height);

}  // namespace shadelab::editor
