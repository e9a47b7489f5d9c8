// An SDL2 window with an OpenGL 3.3 core context and Dear ImGui on it (its SDL2 and OpenGL3 back
// ends), torn down in reverse order; for the rig's ImGui windows (the instructor's, rig-replay's).
// Header-only: the includer links SDL2 and imgui.
#pragma once

#include <SDL2/SDL.h>
#include <imgui.h>

#include <string>

#include "backends/imgui_impl_opengl3.h"
#include "backends/imgui_impl_sdl.h"
#include "console/imgui_background.h"
#include "console/sdl_gl.h"

namespace rig::console {

struct ImGuiSdlWindow {
  SDL_Window* window = nullptr;
  SDL_GLContext context = nullptr;
  bool imgui_sdl = false, imgui_gl = false;
  SdlGl gl;
  ImVec4 clear{0.08f, 0.09f, 0.10f, 1.0f};  // the frame's clear: the panels' background

  ImGuiSdlWindow() = default;
  ImGuiSdlWindow(const ImGuiSdlWindow&) = delete;
  ImGuiSdlWindow& operator=(const ImGuiSdlWindow&) = delete;
  ~ImGuiSdlWindow() {
    if (imgui_gl) ImGui_ImplOpenGL3_Shutdown();
    if (imgui_sdl) ImGui_ImplSDL2_Shutdown();
    if (ImGui::GetCurrentContext() != nullptr) ImGui::DestroyContext();
    if (context != nullptr) SDL_GL_DeleteContext(context);
    if (window != nullptr) SDL_DestroyWindow(window);
    SDL_Quit();
  }

  // x, y < 0: centred. False with *error.
  bool Open(const std::string& title, int x, int y, int width, int height, std::string* error) {
    if (SDL_Init(SDL_INIT_VIDEO) != 0) return *error = std::string("SDL_Init: ") + SDL_GetError(), false;
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    const int px = x >= 0 ? x : static_cast<int>(SDL_WINDOWPOS_CENTERED);
    const int py = y >= 0 ? y : static_cast<int>(SDL_WINDOWPOS_CENTERED);
    window = SDL_CreateWindow(title.c_str(), px, py, width, height, SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE);
    if (window == nullptr) return *error = std::string("SDL_CreateWindow: ") + SDL_GetError(), false;
    context = SDL_GL_CreateContext(window);
    if (context == nullptr) return *error = std::string("SDL_GL_CreateContext (OpenGL 3.3 core): ") + SDL_GetError(), false;
    SDL_GL_MakeCurrent(window, context);
    SDL_GL_SetSwapInterval(0);
    if (!gl.Load()) return *error = "OpenGL entry points missing", false;
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // fixed layout: nothing to remember
    ImGui::StyleColorsDark();
    clear = UseClearedBackground(clear);
    imgui_sdl = ImGui_ImplSDL2_InitForOpenGL(window, context);
    imgui_gl = imgui_sdl && ImGui_ImplOpenGL3_Init("#version 330");
    if (!imgui_gl) return *error = "Dear ImGui back ends failed to start", false;
    return true;
  }

  // Window events into ImGui; true on a request to close. Without a window manager nothing
  // moves the focus on a click, and ImGui's SDL back end reads the mouse only in the focused
  // window: the focus is taken here.
  bool PollEvents() {
    bool quit = false;
    SDL_Event e;
    while (SDL_PollEvent(&e) != 0) {
      ImGui_ImplSDL2_ProcessEvent(&e);
      if (e.type == SDL_QUIT) quit = true;
      if (e.type == SDL_MOUSEBUTTONDOWN || (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_ENTER)) {
        SDL_SetWindowInputFocus(window);
      }
    }
    return quit;
  }

  // ImGui's frame start, the pointer taken wherever it is over this window, focused or not.
  void NewFrame() {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplSDL2_NewFrame();
    if (SDL_GetMouseFocus() == window) {
      int mx = 0, my = 0;
      SDL_GetMouseState(&mx, &my);
      ImGui::GetIO().MousePos = ImVec2(static_cast<float>(mx), static_cast<float>(my));
    }
    ImGui::NewFrame();
  }

  // Renders ImGui's draw data over a cleared frame; *width, *height: the drawable's size.
  void Render(int* width, int* height) {
    ImGui::Render();
    SDL_GL_GetDrawableSize(window, width, height);
    gl.Viewport(0, 0, *width, *height);
    gl.ClearColor(clear.x, clear.y, clear.z, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  }
};

}  // namespace rig::console
