// The mesh a MeshSpec names, built once per spec for the UI thread (the
// wireframe overlay, the pixel inspector, the export); the render worker
// keeps its own.
#pragma once

#include "core/model/mesh.h"
#include "core/model/model.h"
#include "editor/session/log.h"

#include <optional>
#include <string>

namespace shadelab::editor {

class MeshCache {
public:
    // The mesh for `spec`; null when it cannot be built (error() says why, and
    // the first failure for a spec is logged).
    const Mesh* get(const MeshSpec& spec, Log& log);
    // Why the last spec asked for could not be built; empty when it could.
    const std::string& error() const { return error_; }
    // The last spec asked for.
    const MeshSpec& spec() const { return spec_; }

private:
    MeshSpec spec_;
    std::optional<Mesh> mesh_;
    std::string error_;
};

}  // namespace shadelab::editor
