#include "console/window_ui.h"

#include <SDL2/SDL.h>
#include <SDL2/SDL_opengl.h>
#include <imgui.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <chrono>
#include <fstream>

#include "backends/imgui_impl_opengl3.h"
#include "backends/imgui_impl_sdl.h"
#include "console/imgui_background.h"
#include "console/panels.h"
#include "console/sdl_gl.h"
#include "console/virtual_gamepad.h"

namespace rig::console {
namespace {

constexpr float kFineScale = 0.3f;          // Shift held: sticks at 30 %
constexpr int16_t kTriggerPressed = 16384;  // a trigger used as a button: half travel
constexpr double kCapturePeriodS = 0.5;     // screenshot read-back period

using Gl = SdlGl;  // console/sdl_gl.h

// Present's patience with a frame the GL has not finished (a frame takes 3-15 ms in software).
constexpr double kPresentDeadlineS = 0.25;

double SteadyNowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

struct WindowFrontEnd::Impl {
  SDL_Window* window = nullptr;
  SDL_GLContext context = nullptr;
  SDL_GameController* pad = nullptr;
  bool imgui_sdl = false, imgui_gl = false;
  Gl gl;
  ImVec4 clear{0.08f, 0.09f, 0.11f, 1.0f};  // the frame's clear: the panels' background
  GamepadMapping mapping;
  SDL_GameControllerAxis axes[kCraneStickCount] = {};
  WindowSettings settings;
  WindowState ui;  // focus, help, close prompt: what the panels show of the window
  // The virtual gamepad (tests): its joystick, the timeline and how far it has been played.
  SDL_Joystick* virtual_pad = nullptr;
  std::vector<VirtualPadStep> virtual_steps;
  size_t virtual_next = 0;
  double opened_s = 0.0;
  // The pad this console took first: after an unplug only that device is taken again, never
  // another station's (SDL renumbers devices on every plug and unplug).
  SDL_JoystickGUID pad_guid{};
  bool pad_bound = false;
  // Keys already down when the window gained the focus (another trainee's hand on the shared
  // keyboard): ignored until seen released.
  bool stale_key[SDL_NUM_SCANCODES] = {};
  std::string screenshot_file;
  std::string figures_file;
  double last_capture_s = -1e9;
  int64_t frames = 0;           // drawn so far
  GLsync drawn = nullptr;       // the frame Draw left, until Present shows it
  double drawn_s = 0.0;         // when Draw left it (SteadyNowS)
  int64_t captured_frame = -1;  // which one the capture below holds
  int capture_width = 0, capture_height = 0;
  std::vector<uint8_t> capture;  // RGB, top row first (with a screenshot_file)
  DrawnText captured_text;       // that frame's text (with a figures_file)
  std::string title;             // as set on the window (replay mode follows the sim time)

  // Replay mode: the title names the sim time shown, in whole seconds (few X round trips).
  void UpdateReplayTitle(const ConsoleModel& model) {
    const crane_msgs::lcmt_world_state* world = model.world();
    char text[160];
    if (world == nullptr) {
      std::snprintf(text, sizeof text, "REPLAY - %s crane - operator console", settings.crane.c_str());
    } else {
      std::snprintf(text, sizeof text, "REPLAY sim %.0f s - %s crane - operator console",
                    std::floor(static_cast<double>(world->utime) * 1e-6), settings.crane.c_str());
    }
    if (title == text) return;
    title = text;
    SDL_SetWindowTitle(window, title.c_str());
  }

  ~Impl() {
    if (drawn != nullptr) gl.DeleteSync(drawn);
    if (imgui_gl) ImGui_ImplOpenGL3_Shutdown();
    if (imgui_sdl) ImGui_ImplSDL2_Shutdown();
    if (ImGui::GetCurrentContext() != nullptr) ImGui::DestroyContext();
    if (pad != nullptr) SDL_GameControllerClose(pad);
    if (virtual_pad != nullptr) SDL_JoystickClose(virtual_pad);
    if (context != nullptr) SDL_GL_DeleteContext(context);
    if (window != nullptr) SDL_DestroyWindow(window);
    SDL_Quit();
  }

  // True if the named control (a button, or a trigger past half travel) is pressed now.
  bool Pressed(const std::string& name) const {
    if (pad == nullptr || name.empty()) return false;
    if (name == "lefttrigger" || name == "righttrigger") {
      const SDL_GameControllerAxis a = SDL_GameControllerGetAxisFromString(name.c_str());
      return SDL_GameControllerGetAxis(pad, a) > kTriggerPressed;
    }
    const SDL_GameControllerButton b = SDL_GameControllerGetButtonFromString(name.c_str());
    return b != SDL_CONTROLLER_BUTTON_INVALID && SDL_GameControllerGetButton(pad, b) != 0;
  }

  // Opens the gamepad_index-th game controller at start; later only the same device again.
  void OpenPad() {
    if (pad != nullptr) return;
    int seen = 0;
    for (int i = 0; i < SDL_NumJoysticks(); ++i) {
      if (!SDL_IsGameController(i)) continue;
      const SDL_JoystickGUID guid = SDL_JoystickGetDeviceGUID(i);
      const bool ours = pad_bound ? std::memcmp(&guid, &pad_guid, sizeof guid) == 0 : seen++ == settings.gamepad_index;
      if (!ours) continue;
      pad = SDL_GameControllerOpen(i);
      if (pad != nullptr) {
        pad_guid = guid;
        pad_bound = true;
        ui.gamepad = SDL_GameControllerName(pad) != nullptr ? SDL_GameControllerName(pad) : "gamepad";
        SDL_Log("operator-console: gamepad '%s'", ui.gamepad.c_str());
      }
      return;
    }
  }

  bool AttachVirtualPad(std::string* error) {
    SDL_VirtualJoystickDesc desc;
    SDL_zero(desc);
    desc.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
    desc.type = SDL_JOYSTICK_TYPE_GAMECONTROLLER;
    desc.naxes = SDL_CONTROLLER_AXIS_MAX;
    desc.nbuttons = SDL_CONTROLLER_BUTTON_MAX;
    desc.name = "rig virtual gamepad";
    const int index = SDL_JoystickAttachVirtualEx(&desc);
    if (index < 0 || (virtual_pad = SDL_JoystickOpen(index)) == nullptr) {
      *error = std::string("virtual gamepad: ") + SDL_GetError();
      return false;
    }
    return true;
  }

  // Plays the virtual gamepad's steps that are due. The joystick's axes and buttons are in
  // SDL_GameControllerAxis / SDL_GameControllerButton order, which is how SDL maps a virtual
  // joystick of type game controller.
  void PlayVirtualPad() {
    if (virtual_pad == nullptr) return;
    const double t = SteadyNowS() - opened_s;
    for (; virtual_next < virtual_steps.size() && virtual_steps[virtual_next].at_s <= t; ++virtual_next) {
      const VirtualPadStep& step = virtual_steps[virtual_next];
      for (const auto& [name, value] : step.axes) {
        const int axis = SDL_GameControllerGetAxisFromString(name.c_str());
        SDL_JoystickSetVirtualAxis(virtual_pad, axis, static_cast<Sint16>(std::lround(value * 32767.0)));
      }
      for (const auto& [name, value] : step.buttons) {
        const int button = SDL_GameControllerGetButtonFromString(name.c_str());
        SDL_JoystickSetVirtualButton(virtual_pad, button, static_cast<Uint8>(value));
      }
    }
  }

  // Whether this frame is captured (pixels and text alike): every kCapturePeriodS.
  bool CaptureDue() {
    const double now = SteadyNowS();
    if ((screenshot_file.empty() && figures_file.empty()) || now - last_capture_s < kCapturePeriodS) return false;
    last_capture_s = now;
    return true;
  }

  // Keeps the frame just rendered (before the swap) and the text it drew, as one capture.
  void Capture(int width, int height, DrawnText* text) {
    if (!screenshot_file.empty()) gl.ReadRgb(width, height, &capture);
    captured_text.swap(*text);
    captured_frame = frames;
    capture_width = width;
    capture_height = height;
  }
};

WindowFrontEnd::WindowFrontEnd(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
WindowFrontEnd::~WindowFrontEnd() = default;

std::unique_ptr<WindowFrontEnd> WindowFrontEnd::Create(const WindowSettings& settings, const GamepadMapping& mapping,
                                                       std::string* error) {
  // The gamepad is the station's own device: it counts while another window has the keyboard.
  SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
  if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_GAMECONTROLLER) != 0) {
    *error = std::string("SDL_Init: ") + SDL_GetError();
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();  // from here on, ~Impl cleans up SDL
  impl->mapping = mapping;
  impl->settings = settings;
  impl->screenshot_file = settings.screenshot_file;
  impl->figures_file = settings.figures_file;
  impl->ui.station = settings.station;
  impl->ui.crane = settings.crane;
  impl->ui.mapping = &impl->mapping;
  impl->ui.focused = false;
  impl->ui.replay = settings.replay;
  impl->title = settings.title;
  for (int s = 0; s < kCraneStickCount; ++s) {
    impl->axes[s] = mapping.axes[s].control.empty()
                        ? SDL_CONTROLLER_AXIS_INVALID
                        : SDL_GameControllerGetAxisFromString(mapping.axes[s].control.c_str());
  }
  if (!settings.virtual_gamepad_file.empty()) {
    try {
      impl->virtual_steps = LoadVirtualGamepad(settings.virtual_gamepad_file);
    } catch (const std::exception& e) {
      *error = e.what();
      return nullptr;
    }
    if (!impl->AttachVirtualPad(error)) return nullptr;
  }
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  const int x = settings.x >= 0 ? settings.x : static_cast<int>(SDL_WINDOWPOS_CENTERED);
  const int y = settings.y >= 0 ? settings.y : static_cast<int>(SDL_WINDOWPOS_CENTERED);
  impl->window = SDL_CreateWindow(settings.title.c_str(), x, y, settings.width, settings.height,
                                  SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI);
  if (impl->window == nullptr) {
    *error = std::string("SDL_CreateWindow: ") + SDL_GetError();
    return nullptr;
  }
  impl->context = SDL_GL_CreateContext(impl->window);
  if (impl->context == nullptr) {
    *error = std::string("SDL_GL_CreateContext (OpenGL 3.3 core): ") + SDL_GetError();
    return nullptr;
  }
  SDL_GL_MakeCurrent(impl->window, impl->context);
  // No vsync: the loop paces itself (50 Hz commands, 15 Hz frames); a swap that blocked for a
  // display refresh would jitter the command rate.
  SDL_GL_SetSwapInterval(0);
  if (!impl->gl.Load()) {
    *error = "OpenGL entry points missing from the context";
    return nullptr;
  }
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // fixed layout: nothing to remember
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 4.0f;
  impl->clear = UseClearedBackground(ImVec4(0.08f, 0.09f, 0.11f, 1.0f));
  impl->imgui_sdl = ImGui_ImplSDL2_InitForOpenGL(impl->window, impl->context);
  impl->imgui_gl = ImGui_ImplOpenGL3_Init("#version 330 core");
  if (!impl->imgui_sdl || !impl->imgui_gl) {
    *error = "Dear ImGui SDL2 / OpenGL3 back end failed to start";
    return nullptr;
  }
  impl->OpenPad();
  impl->opened_s = SteadyNowS();
  return std::unique_ptr<WindowFrontEnd>(new WindowFrontEnd(std::move(impl)));
}

namespace {

// Keys that act on a press (not held): the window's own (help, close prompt) and the one-shot
// requests, which OperatorControls turns into edges from these levels.
struct KeyPresses {
  bool close_asked = false;  // Esc or the window's close button
  bool confirmed = false;    // Y while the close prompt is up
  bool cancelled = false;    // N (or Esc) while the prompt is up
  bool help = false;         // F1
};

}  // namespace

bool WindowFrontEnd::Poll(RawControls* raw) {
  Impl& m = *impl_;
  m.PlayVirtualPad();
  KeyPresses presses;
  SDL_Event event;
  while (SDL_PollEvent(&event)) {
    ImGui_ImplSDL2_ProcessEvent(&event);
    switch (event.type) {
      case SDL_QUIT:
        presses.close_asked = true;
        break;
      case SDL_WINDOWEVENT:
        if (event.window.event == SDL_WINDOWEVENT_CLOSE) presses.close_asked = true;
        if (event.window.event == SDL_WINDOWEVENT_FOCUS_GAINED) {
          m.ui.focused = true;
          const Uint8* down = SDL_GetKeyboardState(nullptr);
          for (int k = 0; k < SDL_NUM_SCANCODES; ++k) m.stale_key[k] = down[k] != 0;
        }
        if (event.window.event == SDL_WINDOWEVENT_FOCUS_LOST) m.ui.focused = false;
        break;
      case SDL_MOUSEBUTTONDOWN:
        // Without a window manager nothing moves the focus on a click: take it ourselves.
        SDL_RaiseWindow(m.window);
        SDL_SetWindowInputFocus(m.window);
        break;
      case SDL_KEYDOWN:
        if (event.key.repeat != 0) break;
        switch (event.key.keysym.sym) {
          case SDLK_ESCAPE:
            (m.ui.confirm_close ? presses.cancelled : presses.close_asked) = true;
            break;
          case SDLK_y:
            presses.confirmed = m.ui.confirm_close;
            break;
          case SDLK_n:
            presses.cancelled = m.ui.confirm_close;
            break;
          case SDLK_F1:
            presses.help = true;
            break;
          default:
            break;
        }
        break;
      case SDL_CONTROLLERDEVICEADDED:
        m.OpenPad();
        break;
      case SDL_CONTROLLERDEVICEREMOVED:
        if (m.pad != nullptr && event.cdevice.which == SDL_JoystickInstanceID(SDL_GameControllerGetJoystick(m.pad))) {
          SDL_GameControllerClose(m.pad);
          m.pad = nullptr;
          m.ui.gamepad = "LOST - reconnect it";
          m.OpenPad();
        }
        break;
      default:
        break;
    }
  }
  if (presses.help) m.ui.help = !m.ui.help;
  if (presses.close_asked && !m.ui.confirm_close) m.ui.confirm_close = true;
  if (presses.cancelled) m.ui.confirm_close = false;
  if (presses.confirmed) return false;

  // The keyboard only while this window has the focus (SDL keeps the last key state of a window
  // that lost it); nothing of it while the close prompt is up.
  const Uint8* keys = SDL_GetKeyboardState(nullptr);
  for (int k = 0; k < SDL_NUM_SCANCODES; ++k) m.stale_key[k] = m.stale_key[k] && keys[k] != 0;
  const bool keyboard = m.ui.focused && !m.ui.confirm_close;
  auto fresh = [&](SDL_Scancode code) { return m.ui.focused && keys[code] != 0 && !m.stale_key[code]; };
  auto key = [&](SDL_Scancode code) { return keyboard && fresh(code); };
  const float scale = (key(SDL_SCANCODE_LSHIFT) || key(SDL_SCANCODE_RSHIFT)) ? kFineScale : 1.0f;
  auto key_axis = [&](SDL_Scancode plus, SDL_Scancode minus) {
    return scale * static_cast<float>((key(plus) ? 1 : 0) - (key(minus) ? 1 : 0));
  };
  double stick[kCraneStickCount] = {
      key_axis(SDL_SCANCODE_RIGHT, SDL_SCANCODE_LEFT), key_axis(SDL_SCANCODE_A, SDL_SCANCODE_D),
      key_axis(SDL_SCANCODE_UP, SDL_SCANCODE_DOWN), key_axis(SDL_SCANCODE_W, SDL_SCANCODE_S)};
  if (m.pad != nullptr) {
    for (int s = 0; s < kCraneStickCount; ++s) {
      if (m.axes[s] == SDL_CONTROLLER_AXIS_INVALID) continue;
      const double value = SDL_GameControllerGetAxis(m.pad, m.axes[s]) / 32767.0;
      const AxisBinding& b = m.mapping.axes[s];
      stick[s] = std::clamp(stick[s] + b.sign * ShapeAxis(value, b.shaping), -1.0, 1.0);
    }
  }
  raw->sticks.travel_forward = stick[kTravelForward];
  raw->sticks.slew_left = stick[kSlewLeft];
  raw->sticks.boom_up = stick[kBoomUp];
  raw->sticks.hoist_up = stick[kHoistUp];
  raw->dead_man = key(SDL_SCANCODE_SPACE) || m.Pressed(m.mapping.dead_man);
  // The e-stop counts also while the close prompt is up.
  raw->e_stop = fresh(SDL_SCANCODE_E) || m.Pressed(m.mapping.e_stop);
  raw->reset = key(SDL_SCANCODE_BACKSPACE) || m.Pressed(m.mapping.e_stop_reset);
  raw->claim = key(SDL_SCANCODE_C) || m.Pressed(m.mapping.claim);
  raw->release_claim = key(SDL_SCANCODE_X);
  raw->tie = key(SDL_SCANCODE_T) || m.Pressed(m.mapping.tie);
  raw->release = key(SDL_SCANCODE_R) || m.Pressed(m.mapping.release);
  return true;
}

void WindowFrontEnd::Draw(const FrameView& view) {
  Impl& m = *impl_;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  ImGui::NewFrame();
  if (m.settings.replay) m.UpdateReplayTitle(view.model);
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  // A captured frame keeps its pixels and the text it drew together: what the screenshot shows
  // is what the figures file says.
  const bool capture = m.CaptureDue();
  DrawnText text;
  DrawPanels(view, m.ui, size.x, size.y, capture && !m.figures_file.empty() ? &text : nullptr);
  ImGui::Render();
  int width = 0, height = 0;
  SDL_GL_GetDrawableSize(m.window, &width, &height);
  m.gl.Viewport(0, 0, width, height);
  m.gl.ClearColor(m.clear.x, m.clear.y, m.clear.z, 1.0f);
  m.gl.Clear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (capture) m.Capture(width, height, &text);
  ++m.frames;
  if (m.drawn != nullptr) m.gl.DeleteSync(m.drawn);
  m.drawn = m.gl.FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  if (m.drawn == nullptr) {
    SDL_GL_SwapWindow(m.window);  // no fence: shown now, as before Present existed
    return;
  }
  m.drawn_s = SteadyNowS();
  m.gl.Flush();  // llvmpipe's rasteriser threads start on it while the loop reads the keys
}

bool WindowFrontEnd::Present() {
  Impl& m = *impl_;
  if (m.drawn == nullptr) return true;
  // A frame the GL has not finished after kPresentDeadlineS is swapped all the same: the swap
  // then blocks the loop as a hung driver always did, so that the command thread's stale-input
  // watchdog stops the crane, rather than the keys driving it behind a frozen screen.
  const bool overdue = SteadyNowS() - m.drawn_s > kPresentDeadlineS;
  if (!overdue && m.gl.ClientWaitSync(m.drawn, 0, 0) == GL_TIMEOUT_EXPIRED) return false;
  m.gl.DeleteSync(m.drawn);
  m.drawn = nullptr;
  SDL_GL_SwapWindow(m.window);
  return true;
}

bool WindowFrontEnd::WriteFigures(std::string* error) const {
  const Impl& m = *impl_;
  if (m.captured_frame < 0) {
    *error = "no frame was captured";
    return false;
  }
  std::ofstream out(m.figures_file);
  out << "# operator-console --dump-figures: the text of frame " << m.captured_frame << " (" << m.capture_width << "x"
      << m.capture_height << " px)" << (m.screenshot_file.empty() ? "" : ", the frame in " + m.screenshot_file)
      << "; PANEL | LABEL | TEXT\n";
  for (const std::string& line : m.captured_text) out << line << "\n";
  out.close();
  if (!out) {
    *error = "cannot write " + m.figures_file;
    return false;
  }
  return true;
}

bool WindowFrontEnd::WriteScreenshot(std::string* error) const {
  const Impl& m = *impl_;
  if (m.capture.empty()) {
    *error = "no frame was captured";
    return false;
  }
  if (stbi_write_png(m.screenshot_file.c_str(), m.capture_width, m.capture_height, 3, m.capture.data(),
                     m.capture_width * 3) == 0) {
    *error = "cannot write " + m.screenshot_file;
    return false;
  }
  return true;
}

}  // namespace rig::console
