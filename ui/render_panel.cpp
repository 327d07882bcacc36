// Render: how the model is shaded and shown.
#include "core/model/fields.h"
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
    enum_combo(ctx, "shading", render.shading, preset_field("scene.render.shading"));
    enum_combo(ctx, "specular model", render.specular_model, preset_field("scene.render.specular_model"));
    enum_combo(ctx, "viewer", render.viewer, preset_field("scene.render.viewer"));
    enum_combo(ctx, "overflow", render.overflow, preset_field("scene.render.overflow"));
    enum_combo(ctx, "color space", render.color_space, preset_field("scene.render.color_space"));
    checkbox(ctx, "perspective-correct", render.perspective_correct, preset_field("scene.render.perspective_correct"));
    checkbox(ctx, "attenuation limit", render.attenuation_limit, preset_field("scene.render.attenuation_limit"));
    checkbox(ctx, "two-sided", render.two_sided, preset_field("scene.render.two_sided"));
    color_field(ctx, "background", render.background, preset_field("scene.render.background"));

    section("Mesh");
    MeshSpec& mesh = scene.mesh;
    enum_combo(ctx, "shape", mesh.shape, preset_field("scene.mesh.shape"));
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
        int_field(ctx, first, mesh.stacks, preset_field("scene.mesh.stacks"), mesh.shape);
        int_field(ctx, second, mesh.slices, preset_field("scene.mesh.slices"), mesh.shape);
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
    int_field(ctx, "width", render.width, preset_field("scene.render.width"));
    int_field(ctx, "height", render.height, preset_field("scene.render.height"));
    for (int side : {256, 512, 768, 1024}) {
        if (side != 256) ImGui::SameLine();
        const std::string label = std::to_string(side) + "²";
        if (ImGui::Button(label.c_str())) {
            render.width = render.height = side;
            ctx.edited("resolution " + label);
        }
    }

    section("Camera");
    // The loader refuses an eye on its target (no view direction): an edit that
    // would put it there keeps the previous value.
    const Camera before = scene.camera;
    vector_field(ctx, "eye", scene.camera.eye, preset_field("scene.camera.eye"));
    vector_field(ctx, "target", scene.camera.target, preset_field("scene.camera.target"));
    if (scene.camera.eye == scene.camera.target) {
        scene.camera.eye = before.eye;
        scene.camera.target = before.target;
    }
    number_field(ctx, "fov y", scene.camera.fov_y, preset_field("scene.camera.fov_y"), "%.1f°", 0.2f);
    if (ImGui::Button("reset camera")) {
        scene.camera = Camera{};
        ctx.edited("reset camera");
    }
}

}  // namespace shadelab::ui
