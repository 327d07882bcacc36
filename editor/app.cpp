// The editor's window and loop, built like Dear ImGui's example_glfw_opengl3:
// set-up, loop (wait for events, new frame, draw, render, swap), teardown in
// reverse order. Everything the loop draws is in Editor (editor/editor.h).
#include "editor/app.h"

#include "editor/editor.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <chrono>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

namespace shadelab::editor {

namespace {

void glfw_error(int code, const char* description) { std::fprintf(stderr, "shadelab: GLFW error %d: %s\n", code, description); }

}  // namespace

int run_editor(const AppOptions& options) {
    glfwSetErrorCallback(glfw_error);
    if (!glfwInit()) {
        std::fprintf(stderr, "shadelab: cannot open a window (no display?). The headless commands need none: shadelab --help\n");
        return 1;
    }
    // OpenGL 3.0 and GLSL 130, as example_glfw_opengl3 on Linux.
    const char* glsl_version = "#version 130";
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);

    std::optional<Editor> made;
    try {
        made.emplace(options);  // reads the settings (the window size) and the autosave
    } catch (const std::exception& e) {
        std::fprintf(stderr, "shadelab: %s\n", e.what());
        glfwTerminate();
        return 2;  // a bad argument, as the headless commands' kExitBadInput
    }
    Editor& editor = *made;
    const Settings& settings = editor.settings();
    const int width = options.window_width > 0 ? options.window_width : settings.window_width;
    const int height = options.window_height > 0 ? options.window_height : settings.window_height;
    GLFWwindow* window = glfwCreateWindow(width, height, "Shadelab", nullptr, nullptr);
    if (!window) {
        std::fprintf(stderr, "shadelab: cannot create an OpenGL 3 window. The headless commands need none: shadelab --help\n");
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    float scale_x = 1.0f, scale_y = 1.0f;
    glfwGetWindowContentScale(window, &scale_x, &scale_y);
    editor.init_imgui(scale_x);
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init(glsl_version);
    editor.attach(window);

    // At most one frame per refresh of the screen. Where the driver honours the
    // swap interval, glfwSwapBuffers already waits that long and this sleeps
    // not at all; where it does not (Xvfb, llvmpipe) a drag would draw frames
    // back to back, faster than a screen shows them, each one too early for
    // the image its predecessor asked for.
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
    const auto frame_period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / (mode && mode->refreshRate > 0 ? mode->refreshRate : 60)));
    auto frame_start = std::chrono::steady_clock::now() - frame_period;
    while (!editor.should_exit()) {
        std::this_thread::sleep_until(frame_start + frame_period);
        // Sleep until something happens: input, a finished render, the autosave's time.
        editor.wait_for_events();
        frame_start = std::chrono::steady_clock::now();
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        editor.draw();
        ImGui::Render();
        int fb_width = 0, fb_height = 0;
        glfwGetFramebufferSize(window, &fb_width, &fb_height);
        glViewport(0, 0, fb_width, fb_height);
        glClearColor(0.08f, 0.085f, 0.09f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        editor.after_render(fb_width, fb_height);  // the screenshot reads the back buffer here
        editor.set_frame_time(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start).count());
        glfwSwapBuffers(window);
    }

    const int exit_code = editor.shutdown();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return exit_code;
}

}  // namespace shadelab::editor
