#include "instructor/window.h"

#include <SDL2/SDL.h>
#include <SDL2/SDL_opengl.h>
#include <imgui.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "console/imgui_sdl_window.h"
#include "instructor/actions.h"
#include "instructor/panels.h"
#include "instructor/session_view.h"

namespace rig::instructor {
namespace {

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
  console::ImGuiSdlWindow s;
  std::string error;
  const std::string title = options.title.empty() ? "instructor-console - " + station : options.title;
  if (!s.Open(title, options.x, options.y, options.width, options.height, &error)) {
    std::fprintf(stderr, "instructor-console: %s\n", error.c_str());
    return 1;
  }
  ControlsState form;
  LinkView status{station, false, ""};
  const auto start = std::chrono::steady_clock::now();
  int64_t seen_worlds = -1;
  bool quit = false, was_pending = false;
  int width = 0, height = 0;
  // options.max_fps frames a second; the link is served while a frame waits for its turn.
  const auto frame_period = std::chrono::microseconds(1000000 / std::max(1, options.max_fps));
  auto frame_start = std::chrono::steady_clock::now();
  while (!quit) {
    if (s.PollEvents()) quit = true;
    const auto wait = frame_period - (std::chrono::steady_clock::now() - frame_start);
    link->Spin(std::max(1, static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(wait).count())));
    frame_start = std::chrono::steady_clock::now();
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
    s.NewFrame();
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    const std::vector<std::string> words = DrawInstructorPanels(view, status, &form, size.x, size.y);
    s.Render(&width, &height);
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
