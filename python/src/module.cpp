// shadelab._shadelab: the Python module over core (docs/python.md). Image files
// (OpenImageIO) live in shadelab._files, loaded on first use, so that
// `import shadelab` does not pay for OpenImageIO's libraries.
#include "python/src/bindings.h"

PYBIND11_MODULE(_shadelab, m) {
    using namespace shadelab::python;
    m.doc() = "Shadelab's presets, field table, renderer, display bytes, interchange and library.";
    m.attr("__version__") = SHADELAB_VERSION;
    register_errors();
    bind_presets(m);
    bind_fields(m);
    bind_render(m);
    bind_images(m);
    bind_interchange(m);
    bind_library(m);
}
