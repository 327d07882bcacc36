#include "editor/preview_texture.h"

#include <GL/gl.h>

#include <algorithm>
#include <cstring>

namespace shadelab::editor {

PreviewTexture::~PreviewTexture() {
    if (texture_) glDeleteTextures(1, &texture_);
}

void PreviewTexture::upload(const std::uint8_t* rgb, int width, int height, int full_width, int full_height) {
    if (!texture_) glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    if (texture_width_ != full_width || texture_height_ != full_height) {
        // Magnified, nearest: the preview shows the renderer's pixels, not a
        // blend of them. Shrunk to fit, linear: no pixels dropped at random.
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, full_width, full_height, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
        texture_width_ = full_width;
        texture_height_ = full_height;
    }
    image_width_ = std::min(width, texture_width_);
    image_height_ = std::min(height, texture_height_);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, width);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image_width_, image_height_, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
}

std::vector<std::uint8_t> PreviewTexture::read_back() const {
    std::vector<std::uint8_t> whole(std::size_t(texture_width_) * texture_height_ * 3);
    if (!texture_) return {};
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_BYTE, whole.data());
    std::vector<std::uint8_t> image(std::size_t(image_width_) * image_height_ * 3);
    for (int y = 0; y < image_height_; ++y)
        std::memcpy(&image[std::size_t(y) * image_width_ * 3], &whole[std::size_t(y) * texture_width_ * 3], std::size_t(image_width_) * 3);
    return image;
}

unsigned make_texture(const std::uint8_t* rgb, int width, int height, unsigned reuse) {
    GLuint texture = reuse;
    if (!texture) glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, width, height, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    return texture;
}

void delete_texture(unsigned texture) {
    GLuint t = texture;
    if (t) glDeleteTextures(1, &t);
}

std::vector<std::uint8_t> read_framebuffer(int width, int height) {
    std::vector<std::uint8_t> flipped(std::size_t(width) * height * 3), rows(flipped.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, flipped.data());
    for (int y = 0; y < height; ++y)  // OpenGL's rows start at the bottom
        std::memcpy(&rows[std::size_t(y) * width * 3], &flipped[std::size_t(height - 1 - y) * width * 3], std::size_t(width) * 3);
    return rows;
}

}  // namespace shadelab::editor
