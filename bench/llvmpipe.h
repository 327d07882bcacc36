// The reference: Mesa's llvmpipe (through OSMesa) drawing the same frame with a
// GLSL fragment shader that evaluates the same per-pixel Phong equation (or, for
// Gouraud frames, the same equation in the vertex shader). The only file that
// includes OSMesa and OpenGL.
#pragma once

#include "bench/scenes.h"

#include <memory>
#include <string>

namespace shadelab::bench {

class Llvmpipe {
public:
    // Creates an OSMesa core-profile context; LP_NUM_THREADS (read by Mesa when the
    // first context is made) sets llvmpipe's thread count. Throws on failure.
    Llvmpipe();
    ~Llvmpipe();
    Llvmpipe(const Llvmpipe&) = delete;
    Llvmpipe& operator=(const Llvmpipe&) = delete;

    // Uploads the frame's mesh (cached by address) and draws it; returns after glFinish.
    void draw(const Frame& frame);
    // Whether a frame has a reference shader here (Phong and Gouraud shading do, flat does not).
    static bool supports(const Frame& frame);
    std::string renderer_name() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace shadelab::bench
