// Render: how the model is shaded and shown.
#include "core/model/enum_names.h"
#include "ui/panels.h"

namespace shadelab::ui {

namespace {

// A `file` mesh: the glTF asset's path and a browser to choose another.
void mesh_file_field(PanelContext& ctx, MeshSpec& mesh, RenderPanelState& state) {
    const std::filesystem::path current(mesh.path);
    ImGui::TextUnformatted(mesh.path.empty() ? "no file chosen" : current.filename().string().c_str());
    if (!mesh.path.empty()) tooltip(mesh.path.c_str());
    ImGui::SameLine();
    if (ImGui::Button(state.choosing_file ? "close browser" : "choose glTF…")) {
        state.choosing_file = !state.choosing_file;
        if (state.choosing_file && !mesh.path.empty()) {
            state.browser.directory = current.parent_path();
            state.browser.file_name = current.filename().string();
        }
    }
    tooltip("A .gltf or .glb file: every primitive of every mesh node, placed by its node's transform.");
    ctx.place("choose glTF");
    if (mesh.path.empty()) state.choosing_file = true;
    if (!state.choosing_file) return;
    if (auto picked = file_browser(state.browser, ImGui::GetFontSize() * 10.0f, &ctx)) {
        mesh.path = std::filesystem::absolute(*picked).lexically_normal().string();
        state.choosing_file = false;
        ctx.edited("mesh file " + picked->filename().string());
    }
}

}  // namespace

void render_panel(PanelContext& ctx, Scene& scene, RenderPanelState& state) {
    RenderSettings& render = scene.render;
    section("Shading");
    enum_combo(ctx, "shading", render.shading, EnumNames<Shading>::table,
               "flat: one evaluation per polygon at its centroid, with the face normal.\n"
               "gouraud: the equation at each vertex, colours interpolated across the polygon.\n"
               "phong: normals interpolated and renormalised, the equation at every pixel.");
    enum_combo(ctx, "specular model", render.specular_model, EnumNames<SpecularModel>::table,
               "phong: spec = max(R·V, 0)^n with R = 2(N·L)N − L.\n"
               "blinn-phong: spec = max(N·H, 0)^n with the halfway vector H = (L+V)/|L+V|.");
    enum_combo(ctx, "viewer", render.viewer, EnumNames<Viewer>::table,
               "V in the specular term: local = the unit vector from each point to the eye;\n"
               "infinite = one constant direction to the camera (cheaper, flatter highlights).");
    enum_combo(ctx, "overflow", render.overflow, EnumNames<Overflow>::table,
               "I may exceed 1. clamp: each channel to [0,1].\n"
               "normalize: divide the whole image by its largest channel value.");
    checkbox(ctx, "perspective-correct", render.perspective_correct,
             "Interpolate normals, positions and colours with 1/w weights.\n"
             "Off: interpolation in screen space, showing the seed's perspective distortion.");
    color_field(ctx, "background", render.background, 1.0, "The colour of pixels no surface covers.");

    section("Mesh");
    MeshSpec& mesh = scene.mesh;
    enum_combo(ctx, "shape", mesh.shape, EnumNames<MeshShape>::table, "The object the preview draws.");
    if (mesh.shape == MeshShape::file) mesh_file_field(ctx, mesh, state);
    const bool tessellated = mesh.shape == MeshShape::sphere || mesh.shape == MeshShape::torus ||
                             mesh.shape == MeshShape::plane || mesh.shape == MeshShape::corrugated;
    if (tessellated) {
        const bool sphere = mesh.shape == MeshShape::sphere;
        const char* first = sphere ? "stacks" : mesh.shape == MeshShape::torus ? "tube segments" : "rows";
        const char* second = sphere                                ? "slices"
                             : mesh.shape == MeshShape::torus      ? "ring segments"
                             : mesh.shape == MeshShape::corrugated ? "ridges"
                                                                   : "columns";
        int_field(ctx, first, mesh.stacks, sphere ? 2 : 1, kMaxTessellation,
                  "Tessellation: fewer polygons show Gouraud's artifacts.");
        int_field(ctx, second, mesh.slices, sphere ? 3 : 1, kMaxTessellation,
                  "Tessellation: fewer polygons show Gouraud's artifacts.");
        if (ImGui::Button("low-poly")) {
            mesh.stacks = 6;
            mesh.slices = 10;
            ctx.edited("low-poly mesh");
        }
        tooltip("A coarse mesh: Gouraud shading misses highlights and shows a polygonal silhouette.");
        ImGui::SameLine();
        if (ImGui::Button("smooth")) {
            mesh.stacks = 48;
            mesh.slices = 96;
            ctx.edited("smooth mesh");
        }
    }

    section("Preview resolution");
    int_field(ctx, "width", render.width, 16, 2048, "Width of the rendered image in pixels.");
    int_field(ctx, "height", render.height, 16, 2048, "Height of the rendered image in pixels.");
    for (int side : {256, 512, 768, 1024}) {
        if (side != 256) ImGui::SameLine();
        const std::string label = std::to_string(side) + "²";
        if (ImGui::Button(label.c_str())) {
            render.width = render.height = side;
            ctx.edited("resolution " + label);
        }
    }

    section("Camera");
    vector_field(ctx, "eye", scene.camera.eye, -1000, 1000, "The eye position (left-drag in the preview orbits it).");
    vector_field(ctx, "target", scene.camera.target, -1000, 1000, "The point the camera looks at.");
    number_field(ctx, "fov y", scene.camera.fov_y, 1.0, 179.0, "%.1f°", "Vertical field of view in degrees.", 0.2f);
    if (ImGui::Button("reset camera")) {
        scene.camera = Camera{};
        ctx.edited("reset camera");
    }
}

}  // namespace shadelab::ui
