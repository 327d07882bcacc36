// Preview: the CPU render, fitted to the panel, with orbit, zoom and light dragging.
#include "core/model/camera.h"
#include "ui/panels.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace shadelab::ui {

namespace {

constexpr double kOrbitRadiansPerPixel = 0.01;
constexpr double kMaxPitch = 1.55;  // just short of the poles, where "up" would flip

// Turns `offset` (from a centre) by yaw about y and pitch towards y, keeping its length.
Vec3 turn(const Vec3& offset, double yaw_delta, double pitch_delta) {
    const double r = glm::length(offset);
    if (!(r > 0.0)) return offset;
    const double yaw = std::atan2(offset.x, offset.z) + yaw_delta;
    const double pitch = std::clamp(std::asin(std::clamp(offset.y / r, -1.0, 1.0)) + pitch_delta, -kMaxPitch, kMaxPitch);
    return r * Vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
}

void orbit(Camera& camera, ImVec2 delta) {
    camera.eye = camera.target + turn(camera.eye - camera.target, -delta.x * kOrbitRadiansPerPixel, delta.y * kOrbitRadiansPerPixel);
}

void zoom(Camera& camera, float wheel) {
    const Vec3 offset = camera.eye - camera.target;
    const double r = glm::length(offset);
    if (!(r > 0.0)) return;
    const double scaled = std::clamp(r * std::pow(0.9, wheel), 0.5, 200.0);
    camera.eye = camera.target + offset * (scaled / r);
}

// Moves a point light in the plane facing the camera (so it follows the
// mouse), or turns a directional light's direction like an orbit.
void drag_light(Light& light, const Camera& camera, ImVec2 delta, float pixels_per_image_height) {
    if (light.type == LightType::directional) {
        light.direction = -turn(-light.direction, -delta.x * kOrbitRadiansPerPixel, delta.y * kOrbitRadiansPerPixel);
        return;
    }
    const Vec3 forward = glm::normalize(camera.target - camera.eye);
    Vec3 right = glm::cross(forward, camera.up);
    if (!(glm::length(right) > 1e-9)) return;
    right = glm::normalize(right);
    const Vec3 up = glm::cross(right, forward);
    const double depth = std::max(0.1, glm::dot(light.position - camera.eye, forward));
    const double world_per_pixel = 2.0 * depth * std::tan(camera.fov_y * 3.14159265358979 / 360.0) / pixels_per_image_height;
    light.position += (right * double(delta.x) - up * double(delta.y)) * world_per_pixel;
}

void draw_wireframe(ImDrawList* draw, const Mesh& mesh, const Scene& scene, ImVec2 origin, ImVec2 size) {
    const Projection projection = make_projection(scene.camera, scene.render.width, scene.render.height);
    std::vector<ImVec2> screen(mesh.positions.size());
    std::vector<bool> visible(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const glm::vec4 c = projection.to_clip(mesh.positions[v]);
        visible[v] = c.w >= kNearPlane;
        if (visible[v])
            screen[v] = ImVec2(origin.x + (c.x / c.w + 1.0f) * 0.5f * size.x, origin.y + (1.0f - c.y / c.w) * 0.5f * size.y);
    }
    const ImU32 colour = IM_COL32(120, 230, 255, 110);
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
        const std::uint32_t* i = &mesh.indices[3 * t];
        if (!visible[i[0]] || !visible[i[1]] || !visible[i[2]]) continue;
        const ImVec2 a = screen[i[0]], b = screen[i[1]], c = screen[i[2]];
        // Back faces are culled as the rasterizer culls them (clockwise on screen, y down).
        if ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) >= 0.0f) continue;
        const ImVec2 points[3] = {a, b, c};
        draw->AddPolyline(points, 3, colour, ImDrawFlags_Closed, 1.0f);
    }
}

}  // namespace

void preview_panel(PanelContext& ctx, Scene& scene, const PreviewImage& image, PreviewState& state, int selected_light,
                   const Mesh* mesh) {
    ImVec2 avail = ImGui::GetContentRegionAvail();
    avail.y = std::max(1.0f, avail.y - state.reserve_bottom);
    const float image_w = float(image.image_width > 0 ? image.image_width : scene.render.width);
    const float image_h = float(image.image_height > 0 ? image.image_height : scene.render.height);
    const float scale = std::max(1e-3f, std::min(avail.x / image_w, avail.y / image_h));
    const ImVec2 size(image_w * scale, image_h * scale);
    const ImVec2 cursor = ImGui::GetCursorScreenPos();
    const ImVec2 origin(std::floor(cursor.x + (avail.x - size.x) * 0.5f), std::floor(cursor.y + (avail.y - size.y) * 0.5f));
    const ImVec2 end(origin.x + size.x, origin.y + size.y);
    state.image_min = origin;
    state.image_max = end;

    ImGui::SetCursorScreenPos(origin);
    ImGui::InvisibleButton("##preview", ImVec2(std::max(size.x, 1.0f), std::max(size.y, 1.0f)),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    ctx.place("preview");
    ImDrawList* draw = ImGui::GetWindowDrawList();
    if (image.texture && image.texture_width > 0 && image.texture_height > 0) {
        const ImVec2 uv1(float(image.image_width) / float(image.texture_width), float(image.image_height) / float(image.texture_height));
        draw->AddImage(image.texture, origin, end, ImVec2(0, 0), uv1);
    } else {
        draw->AddRectFilled(origin, end, IM_COL32(20, 20, 24, 255));
    }
    if (state.wireframe && mesh) draw_wireframe(draw, *mesh, scene, origin, size);
    const Projection projection = make_projection(scene.camera, scene.render.width, scene.render.height);
    const auto to_screen = [&](const Vec3& p, ImVec2& out) {
        const glm::vec4 c = projection.to_clip(glm::vec3(p));
        if (!(c.w >= kNearPlane)) return false;
        out = ImVec2(origin.x + (c.x / c.w + 1.0f) * 0.5f * size.x, origin.y + (1.0f - c.y / c.w) * 0.5f * size.y);
        return true;
    };
    // The selected point light, where right-drag moves it.
    if (selected_light >= 0 && selected_light < int(scene.lights.size())) {
        const Light& light = scene.lights[selected_light];
        ImVec2 at;
        if (light.type == LightType::point && to_screen(light.position, at) && at.x >= origin.x && at.x <= end.x &&
            at.y >= origin.y && at.y <= end.y) {
            draw->AddCircle(at, 7.0f, IM_COL32(255, 200, 90, 230), 16, 2.0f);
            const std::string label = std::to_string(selected_light + 1);
            draw->AddText(ImVec2(at.x + 9, at.y - 9), IM_COL32(255, 200, 90, 230), label.c_str());
        }
    }
    if (image.split >= 0.0f && image.split <= 1.0f) {
        const float x = origin.x + image.split * size.x;
        draw->AddLine(ImVec2(x, origin.y), ImVec2(x, end.y), IM_COL32(255, 255, 255, 200), 1.5f);
    }

    const ImGuiIO& io = ImGui::GetIO();
    state.hovered.reset();
    if (ImGui::IsItemHovered() || ImGui::IsItemActive()) {
        const int x = int(std::floor((io.MousePos.x - origin.x) / size.x * scene.render.width));
        const int y = int(std::floor((io.MousePos.y - origin.y) / size.y * scene.render.height));
        if (x >= 0 && y >= 0 && x < scene.render.width && y < scene.render.height) state.hovered = glm::ivec2(x, y);
    }
    // The inspected pixel, outlined (a small cross when pixels are smaller than the outline).
    if (state.hovered && !ImGui::IsItemActive()) {
        const float px = size.x / float(scene.render.width), py = size.y / float(scene.render.height);
        const ImVec2 a(origin.x + float(state.hovered->x) * px, origin.y + float(state.hovered->y) * py);
        const ImVec2 centre(a.x + px * 0.5f, a.y + py * 0.5f);
        const ImU32 ink = IM_COL32(255, 255, 255, 160);
        if (px >= 4.0f) {
            draw->AddRect(a, ImVec2(a.x + px, a.y + py), ink);
        } else {
            draw->AddLine(ImVec2(centre.x - 6, centre.y), ImVec2(centre.x - 2, centre.y), ink);
            draw->AddLine(ImVec2(centre.x + 2, centre.y), ImVec2(centre.x + 6, centre.y), ink);
            draw->AddLine(ImVec2(centre.x, centre.y - 6), ImVec2(centre.x, centre.y - 2), ink);
            draw->AddLine(ImVec2(centre.x, centre.y + 2), ImVec2(centre.x, centre.y + 6), ink);
        }
    }
    if (ImGui::IsItemActive() && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
        if (io.MouseDown[0]) {
            orbit(scene.camera, io.MouseDelta);
            ctx.edited("orbit camera");
        } else if (io.MouseDown[1] && selected_light >= 0 && selected_light < int(scene.lights.size())) {
            drag_light(scene.lights[selected_light], scene.camera, io.MouseDelta, size.y);
            ctx.edited("move light " + std::to_string(selected_light + 1));
        }
    }
    if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f) {
        zoom(scene.camera, io.MouseWheel);
        ctx.edited("zoom camera");
    }
}

}  // namespace shadelab::ui
