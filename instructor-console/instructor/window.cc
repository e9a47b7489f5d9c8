#include "instructor/window.h"

#include <SDL2/SDL.h>
#include <SDL2/SDL_opengl.h>
#include <imgui.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "backends/imgui_impl_opengl3.h"
#include "backends/imgui_impl_sdl.h"
#include "console/sdl_gl.h"
#include "instructor/actions.h"
#include "instructor/panels.h"
#include "instructor/session_view.h"

namespace rig::instructor {
namespace {

// SDL, the window, the GL context and ImGui, torn down in reverse order.
struct Session {
  SDL_Window* window = nullptr;
  SDL_GLContext context = nullptr;
  bool imgui_sdl = false, imgui_gl = false;
  console::SdlGl gl;
  ~Session() {
    if (imgui_gl) ImGui_ImplOpenGL3_Shutdown();
    if (imgui_sdl) ImGui_ImplSDL2_Shutdown();
    if (ImGui::GetCurrentContext() != nullptr) ImGui::DestroyContext();
    if (context != nullptr) SDL_GL_DeleteContext(context);
    if (window != nullptr) SDL_DestroyWindow(window);
    SDL_Quit();
  }
  bool Open(const WindowOptions& o, const std::string& title, std::string* error) {
    if (SDL_Init(SDL_INIT_VIDEO) != 0) return *error = std::string("SDL_Init: ") + SDL_GetError(), false;
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    const int x = o.x >= 0 ? o.x : static_cast<int>(SDL_WINDOWPOS_CENTERED);
    const int y = o.y >= 0 ? o.y : static_cast<int>(SDL_WINDOWPOS_CENTERED);
    window = SDL_CreateWindow(title.c_str(), x, y, o.width, o.height, SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE);
    if (window == nullptr) return *error = std::string("SDL_CreateWindow: ") + SDL_GetError(), false;
    context = SDL_GL_CreateContext(window);
    if (context == nullptr) return *error = std::string("SDL_GL_CreateContext (OpenGL 3.3 core): ") + SDL_GetError(), false;
    SDL_GL_MakeCurrent(window, context);
    SDL_GL_SetSwapInterval(0);
    if (!gl.Load()) return *error = "OpenGL entry points missing", false;
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // fixed layout: nothing to remember
    ImGui::StyleColorsDark();
    imgui_sdl = ImGui_ImplSDL2_InitForOpenGL(window, context);
    imgui_gl = imgui_sdl && ImGui_ImplOpenGL3_Init("#version 330");
    if (!imgui_gl) return *error = "Dear ImGui back ends failed to start", false;
    return true;
  }
};

// How the finished action went, in one line for the controls panel.
std::string Verdict(const Link& link) {
  const Outcome& o = link.last();
  const std::string& words = link.last_action().words;
  if (o.publish_failed) return words + ": cannot publish on LCM";
  if (!o.confirmed) {
    return words + ": not confirmed by physics-proc in time (physics-proc running? another process signing with this key?)";
  }
  if (o.refused) return words + ": REFUSED - " + o.report;
  return words + ": done" + (o.report.empty() ? "" : " - " + o.report);
}

}  // namespace

int RunWindow(Link* link, const std::string& station, const WindowOptions& options) {
  SessionView view;
  link->on_event = [&view](const crane_msgs::lcmt_alarm& a, bool instructor) { view.OnEvent(a, instructor); };
  link->on_scene = [&view](const crane_msgs::lcmt_scene_description& d) { view.OnScene(d); };
  Session s;
  std::string error;
  const std::string title = options.title.empty() ? "instructor-console - " + station : options.title;
  if (!s.Open(options, title, &error)) {
    std::fprintf(stderr, "instructor-console: %s\n", error.c_str());
    return 1;
  }
  ControlsState form;
  LinkView status{station, false, ""};
  const auto start = std::chrono::steady_clock::now();
  int64_t seen_worlds = -1;
  bool quit = false, was_pending = false;
  int width = 0, height = 0;
  while (!quit) {
    SDL_Event e;
    while (SDL_PollEvent(&e) != 0) {
      ImGui_ImplSDL2_ProcessEvent(&e);
      if (e.type == SDL_QUIT) quit = true;
      // Without a window manager nothing moves the focus on a click, and ImGui's SDL back end
      // reads the mouse only in the focused window: take the focus ourselves.
      if (e.type == SDL_MOUSEBUTTONDOWN || (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_ENTER)) {
        SDL_SetWindowInputFocus(s.window);
      }
    }
    link->Spin(15);
    link->Tick();
    if (link->world() != nullptr && link->world_count() != seen_worlds) {
      seen_worlds = link->world_count();
      view.OnWorld(*link->world());
    }
    if (was_pending && !link->pending()) {
      status.last = Verdict(*link);
      std::fprintf(stderr, "instructor-console: %s\n", status.last.c_str());
    }
    was_pending = status.sending = link->pending();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplSDL2_NewFrame();
    if (SDL_GetMouseFocus() == s.window) {  // where the pointer is, focused or not
      int mx = 0, my = 0;
      SDL_GetMouseState(&mx, &my);
      ImGui::GetIO().MousePos = ImVec2(static_cast<float>(mx), static_cast<float>(my));
    }
    ImGui::NewFrame();
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    const std::vector<std::string> words = DrawInstructorPanels(view, status, &form, size.x, size.y);
    ImGui::Render();
    SDL_GL_GetDrawableSize(s.window, &width, &height);
    s.gl.Viewport(0, 0, width, height);
    s.gl.ClearColor(0.08f, 0.09f, 0.10f, 1.0f);
    s.gl.Clear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (!words.empty()) {
      Action action;
      if (std::string why = ParseAction(words, &action); !why.empty()) {
        status.last = "not sent: " + why;
        std::fprintf(stderr, "instructor-console: %s\n", status.last.c_str());
      } else {
        std::fprintf(stderr, "instructor-console: %s sent (window)\n", action.words.c_str());
        link->Begin(action, options.confirm_s);
        was_pending = status.sending = true;
      }
    }
    const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (options.duration_s > 0.0 && elapsed_s >= options.duration_s) quit = true;
    if (quit && !options.screenshot_file.empty()) {
      std::vector<uint8_t> rgb;
      s.gl.ReadRgb(width, height, &rgb);
      if (stbi_write_png(options.screenshot_file.c_str(), width, height, 3, rgb.data(), width * 3) == 0) {
        std::fprintf(stderr, "instructor-console: cannot write the screenshot %s\n", options.screenshot_file.c_str());
        return 1;
      }
    }
    SDL_GL_SwapWindow(s.window);
  }
  return 0;
}

}  // namespace rig::instructor
