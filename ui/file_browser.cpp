#include "ui/file_browser.h"

#include "ui/theme.h"
#include "ui/widgets.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <system_error>

namespace shadelab::ui {

namespace {

struct Entry {
    std::string name;
    bool directory;
};

bool wanted(const FileBrowser& browser, const std::filesystem::path& path) {
    if (browser.extensions.empty()) return true;
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return std::find(browser.extensions.begin(), browser.extensions.end(), ext) != browser.extensions.end();
}

std::vector<Entry> list(FileBrowser& browser) {
    std::vector<Entry> entries;
    std::error_code ec;
    std::filesystem::directory_iterator it(browser.directory, std::filesystem::directory_options::skip_permission_denied, ec);
    if (ec) {
        browser.error = browser.directory.string() + ": " + ec.message();
        return entries;
    }
    browser.error.clear();
    for (; it != std::filesystem::directory_iterator(); it.increment(ec)) {
        if (ec) break;
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        const bool directory = it->is_directory(ec);
        if (directory || wanted(browser, it->path())) entries.push_back({name, directory});
    }
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
        return a.directory != b.directory ? a.directory : a.name < b.name;
    });
    return entries;
}

}  // namespace

std::optional<std::filesystem::path> file_browser(FileBrowser& browser, float height, PanelContext* ctx) {
    std::optional<std::filesystem::path> result;
    if (browser.directory.empty()) browser.directory = std::filesystem::current_path();

    std::string folder = browser.directory.string();
    ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 3.0f);
    if (ImGui::InputText("##folder", &folder, ImGuiInputTextFlags_EnterReturnsTrue)) browser.directory = folder;
    ImGui::SameLine();
    if (ImGui::ArrowButton("##parent", ImGuiDir_Up) && browser.directory.has_parent_path())
        browser.directory = browser.directory.parent_path();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Parent folder");

    const std::vector<Entry> entries = list(browser);
    if (ImGui::BeginChild("##entries", ImVec2(0, height), true)) {
        if (!browser.error.empty()) ImGui::TextColored(kErrorColour, "%s", browser.error.c_str());
        for (const Entry& e : entries) {
            const std::string label = (e.directory ? "[dir]  " : "       ") + e.name;
            if (ImGui::Selectable(label.c_str(), !e.directory && e.name == browser.file_name,
                                  ImGuiSelectableFlags_AllowDoubleClick)) {
                if (e.directory) {
                    browser.directory /= e.name;
                } else {
                    browser.file_name = e.name;
                    if (ImGui::IsMouseDoubleClicked(0)) result = browser.chosen();
                }
            }
            if (ctx) ctx->place("entry " + e.name);
        }
    }
    ImGui::EndChild();
    ImGui::SetNextItemWidth(-1);
    if (ImGui::InputTextWithHint("##name", "file name", &browser.file_name, ImGuiInputTextFlags_EnterReturnsTrue) &&
        !browser.file_name.empty())
        result = browser.chosen();
    if (result && browser.must_exist && !std::filesystem::is_regular_file(*result)) {
        browser.error = result->string() + ": no such file";
        result.reset();
    }
    return result;
}

}  // namespace shadelab::ui
