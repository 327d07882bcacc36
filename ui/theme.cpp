#include "ui/theme.h"

#include <imgui.h>

#include <filesystem>

namespace shadelab::ui {

Fonts load_fonts(float scale) {
    ImGuiIO& io = ImGui::GetIO();
    Fonts fonts;
    std::error_code ec;
    if (std::filesystem::is_regular_file(kFontPath, ec)) {
        static const ImWchar ranges[] = {
            0x0020, 0x00FF,  // Basic Latin, Latin-1 (·, ², °)
            0x0370, 0x03FF,  // Greek (θ, λ)
            0x2000, 0x206F,  // punctuation (—, …)
            0x2070, 0x209F,  // super- and subscripts
            0x2190, 0x21FF,  // arrows
            0x2200, 0x22FF,  // mathematical operators (Σ, ≤, ·)
            0,
        };
        ImFontConfig config;
        config.OversampleH = 2;
        if (io.Fonts->AddFontFromFileTTF(kFontPath, 15.0f * scale, &config, ranges)) fonts.dejavu = true;
    }
    if (!fonts.dejavu) {
        ImFontConfig config;
        config.SizePixels = 13.0f * scale;
        io.Fonts->AddFontDefault(&config);
    }
    return fonts;
}

void apply_theme(float scale) {
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 0.0f;
    style.ChildRounding = 3.0f;
    style.FrameRounding = 3.0f;
    style.GrabRounding = 3.0f;
    style.PopupRounding = 4.0f;
    style.TabRounding = 3.0f;
    style.WindowBorderSize = 1.0f;
    style.FramePadding = ImVec2(6, 3);
    style.ItemSpacing = ImVec2(8, 5);
    style.WindowPadding = ImVec2(10, 8);
    style.ScrollbarSize = 12.0f;
    style.GrabMinSize = 8.0f;

    // Neutral greys with one warm accent (the colour of a specular highlight on gold).
    ImVec4* c = style.Colors;
    const ImVec4 accent(0.95f, 0.66f, 0.26f, 1.00f);
    const ImVec4 accent_dim(0.75f, 0.50f, 0.18f, 1.00f);
    c[ImGuiCol_Text] = ImVec4(0.90f, 0.90f, 0.91f, 1.00f);
    c[ImGuiCol_TextDisabled] = ImVec4(0.52f, 0.53f, 0.56f, 1.00f);
    c[ImGuiCol_WindowBg] = ImVec4(0.120f, 0.125f, 0.135f, 1.00f);
    c[ImGuiCol_ChildBg] = ImVec4(0.100f, 0.105f, 0.115f, 1.00f);
    c[ImGuiCol_PopupBg] = ImVec4(0.13f, 0.135f, 0.145f, 0.98f);
    c[ImGuiCol_Border] = ImVec4(0.24f, 0.25f, 0.27f, 1.00f);
    c[ImGuiCol_FrameBg] = ImVec4(0.19f, 0.20f, 0.22f, 1.00f);
    c[ImGuiCol_FrameBgHovered] = ImVec4(0.25f, 0.26f, 0.29f, 1.00f);
    c[ImGuiCol_FrameBgActive] = ImVec4(0.29f, 0.30f, 0.33f, 1.00f);
    c[ImGuiCol_TitleBg] = c[ImGuiCol_TitleBgActive] = c[ImGuiCol_TitleBgCollapsed] = ImVec4(0.09f, 0.095f, 0.10f, 1.00f);
    c[ImGuiCol_MenuBarBg] = ImVec4(0.09f, 0.095f, 0.10f, 1.00f);
    c[ImGuiCol_CheckMark] = accent;
    c[ImGuiCol_SliderGrab] = accent_dim;
    c[ImGuiCol_SliderGrabActive] = accent;
    c[ImGuiCol_Button] = ImVec4(0.22f, 0.23f, 0.25f, 1.00f);
    c[ImGuiCol_ButtonHovered] = ImVec4(0.30f, 0.31f, 0.34f, 1.00f);
    c[ImGuiCol_ButtonActive] = accent_dim;
    c[ImGuiCol_Header] = ImVec4(0.24f, 0.25f, 0.28f, 1.00f);
    c[ImGuiCol_HeaderHovered] = ImVec4(0.30f, 0.31f, 0.34f, 1.00f);
    c[ImGuiCol_HeaderActive] = ImVec4(0.36f, 0.37f, 0.40f, 1.00f);
    c[ImGuiCol_Separator] = c[ImGuiCol_Border];
    c[ImGuiCol_Tab] = ImVec4(0.15f, 0.155f, 0.165f, 1.00f);
    c[ImGuiCol_TabHovered] = ImVec4(0.30f, 0.31f, 0.34f, 1.00f);
    c[ImGuiCol_TabActive] = ImVec4(0.24f, 0.25f, 0.28f, 1.00f);
    c[ImGuiCol_TabUnfocused] = c[ImGuiCol_Tab];
    c[ImGuiCol_TabUnfocusedActive] = c[ImGuiCol_TabActive];
    c[ImGuiCol_PlotLines] = ImVec4(0.85f, 0.86f, 0.88f, 1.00f);
    c[ImGuiCol_PlotHistogram] = accent;
    c[ImGuiCol_TextSelectedBg] = ImVec4(0.95f, 0.66f, 0.26f, 0.35f);
    c[ImGuiCol_ResizeGrip] = ImVec4(0.30f, 0.31f, 0.34f, 0.50f);
    c[ImGuiCol_ResizeGripHovered] = accent_dim;
    c[ImGuiCol_ResizeGripActive] = accent;
    c[ImGuiCol_TableRowBgAlt] = ImVec4(1.0f, 1.0f, 1.0f, 0.03f);
    c[ImGuiCol_ModalWindowDimBg] = ImVec4(0.0f, 0.0f, 0.0f, 0.55f);
    style.ScaleAllSizes(scale);
}

}  // namespace shadelab::ui
