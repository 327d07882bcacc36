#include "editor/session/mesh_cache.h"

#include "core/formats/mesh_source.h"

#include <exception>

namespace shadelab::editor {

const Mesh* MeshCache::get(const MeshSpec& spec, Log& log) {
    if (spec_ == spec && (mesh_ || !error_.empty())) return mesh_ ? &*mesh_ : nullptr;
    spec_ = spec;
    mesh_.reset();
    error_.clear();
    try {
        mesh_ = build_mesh(spec);
    } catch (const std::exception& e) {
        error_ = e.what();
        log.error("mesh: " + error_);
    }
    return mesh_ ? &*mesh_ : nullptr;
}

}  // namespace shadelab::editor
