#include "console/window_ui.h"

#include <SDL2/SDL.h>
#include <SDL2/SDL_opengl.h>
#include <imgui.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <chrono>

#include "backends/imgui_impl_opengl3.h"
#include "backends/imgui_impl_sdl.h"
#include "console/panels.h"

namespace rig::console {
namespace {

constexpr float kFineScale = 0.3f;          // Shift held: sticks at 30 %
constexpr int16_t kTriggerPressed = 16384;  // a trigger used as a button: half travel
constexpr double kCapturePeriodS = 0.5;     // screenshot read-back period

// The few GL entry points used outside ImGui's backend, fetched from the context (the backend
// has its own loader), so that the console does not link libGL itself.
struct Gl {
  void(APIENTRY* Viewport)(GLint, GLint, GLsizei, GLsizei) = nullptr;
  void(APIENTRY* ClearColor)(GLfloat, GLfloat, GLfloat, GLfloat) = nullptr;
  void(APIENTRY* Clear)(GLbitfield) = nullptr;
  void(APIENTRY* PixelStorei)(GLenum, GLint) = nullptr;
  void(APIENTRY* ReadPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*) = nullptr;
  bool Load() {
    Viewport = reinterpret_cast<decltype(Viewport)>(SDL_GL_GetProcAddress("glViewport"));
    ClearColor = reinterpret_cast<decltype(ClearColor)>(SDL_GL_GetProcAddress("glClearColor"));
    Clear = reinterpret_cast<decltype(Clear)>(SDL_GL_GetProcAddress("glClear"));
    PixelStorei = reinterpret_cast<decltype(PixelStorei)>(SDL_GL_GetProcAddress("glPixelStorei"));
    ReadPixels = reinterpret_cast<decltype(ReadPixels)>(SDL_GL_GetProcAddress("glReadPixels"));
    return Viewport && ClearColor && Clear && PixelStorei && ReadPixels;
  }
};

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
  GamepadMapping mapping;
  SDL_GameControllerAxis axes[kCraneStickCount] = {};
  bool e_stop = false;
  // Previous state of the gamepad's e-stop, tie and release controls, for press edges.
  bool previous_e_stop = false, previous_tie = false, previous_release = false;
  std::string screenshot_file;
  double last_capture_s = -1e9;
  int capture_width = 0, capture_height = 0;
  std::vector<uint8_t> capture;  // RGB, top row first

  ~Impl() {
    if (imgui_gl) ImGui_ImplOpenGL3_Shutdown();
    if (imgui_sdl) ImGui_ImplSDL2_Shutdown();
    if (ImGui::GetCurrentContext() != nullptr) ImGui::DestroyContext();
    if (pad != nullptr) SDL_GameControllerClose(pad);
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

  void OpenFirstPad() {
    if (pad != nullptr) return;
    for (int i = 0; i < SDL_NumJoysticks(); ++i) {
      if (!SDL_IsGameController(i)) continue;
      pad = SDL_GameControllerOpen(i);
      if (pad != nullptr) {
        SDL_Log("operator-console: gamepad '%s'", SDL_GameControllerName(pad));
        return;
      }
    }
  }

  void Capture(int width, int height) {
    const double now = SteadyNowS();
    if (screenshot_file.empty() || now - last_capture_s < kCapturePeriodS) return;
    last_capture_s = now;
    std::vector<uint8_t> bottom_up(static_cast<size_t>(width) * height * 3);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
    capture.resize(bottom_up.size());
    const size_t row = static_cast<size_t>(width) * 3;
    for (int y = 0; y < height; ++y) {
      std::copy_n(bottom_up.data() + row * (height - 1 - y), row, capture.data() + row * y);
    }
    capture_width = width;
    capture_height = height;
  }
};

WindowFrontEnd::WindowFrontEnd(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
WindowFrontEnd::~WindowFrontEnd() = default;

std::unique_ptr<WindowFrontEnd> WindowFrontEnd::Create(int width, int height, const std::string& title,
                                                       const GamepadMapping& mapping,
                                                       const std::string& screenshot_file, std::string* error) {
  if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_GAMECONTROLLER) != 0) {
    *error = std::string("SDL_Init: ") + SDL_GetError();
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();  // from here on, ~Impl cleans up SDL
  impl->mapping = mapping;
  impl->screenshot_file = screenshot_file;
  for (int s = 0; s < kCraneStickCount; ++s) {
    impl->axes[s] = mapping.axes[s].control.empty()
                        ? SDL_CONTROLLER_AXIS_INVALID
                        : SDL_GameControllerGetAxisFromString(mapping.axes[s].control.c_str());
  }
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  impl->window = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width, height,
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
  // No vsync: the loop paces itself (50 Hz commands, 60 Hz frames); a swap that blocked for a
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
  impl->imgui_sdl = ImGui_ImplSDL2_InitForOpenGL(impl->window, impl->context);
  impl->imgui_gl = ImGui_ImplOpenGL3_Init("#version 330 core");
  if (!impl->imgui_sdl || !impl->imgui_gl) {
    *error = "Dear ImGui SDL2 / OpenGL3 back end failed to start";
    return nullptr;
  }
  impl->OpenFirstPad();
  return std::unique_ptr<WindowFrontEnd>(new WindowFrontEnd(std::move(impl)));
}

bool WindowFrontEnd::Poll(StickInput* input) {
  Impl& m = *impl_;
  SDL_Event event;
  bool quit = false;
  while (SDL_PollEvent(&event)) {
    ImGui_ImplSDL2_ProcessEvent(&event);
    switch (event.type) {
      case SDL_QUIT:
        quit = true;
        break;
      case SDL_WINDOWEVENT:
        if (event.window.event == SDL_WINDOWEVENT_CLOSE) quit = true;
        break;
      case SDL_KEYDOWN:
        if (event.key.repeat != 0) break;
        switch (event.key.keysym.sym) {
          case SDLK_ESCAPE:
            quit = true;
            break;
          case SDLK_e:
            m.e_stop = !m.e_stop;
            break;
          case SDLK_t:
            input->tie = true;
            break;
          case SDLK_r:
            input->release = true;
            break;
          default:
            break;
        }
        break;
      case SDL_CONTROLLERDEVICEADDED:
        m.OpenFirstPad();
        break;
      case SDL_CONTROLLERDEVICEREMOVED:
        if (m.pad != nullptr && event.cdevice.which == SDL_JoystickInstanceID(SDL_GameControllerGetJoystick(m.pad))) {
          SDL_GameControllerClose(m.pad);
          m.pad = nullptr;
          m.OpenFirstPad();
        }
        break;
      default:
        break;
    }
  }
  const Uint8* keys = SDL_GetKeyboardState(nullptr);
  const float scale = (keys[SDL_SCANCODE_LSHIFT] || keys[SDL_SCANCODE_RSHIFT]) ? kFineScale : 1.0f;
  auto key_axis = [&](SDL_Scancode plus, SDL_Scancode minus) {
    return scale * static_cast<float>((keys[plus] ? 1 : 0) - (keys[minus] ? 1 : 0));
  };
  double stick[kCraneStickCount] = {
      key_axis(SDL_SCANCODE_RIGHT, SDL_SCANCODE_LEFT), key_axis(SDL_SCANCODE_A, SDL_SCANCODE_D),
      key_axis(SDL_SCANCODE_UP, SDL_SCANCODE_DOWN), key_axis(SDL_SCANCODE_W, SDL_SCANCODE_S)};
  if (m.pad != nullptr) {
    for (int s = 0; s < kCraneStickCount; ++s) {
      if (m.axes[s] == SDL_CONTROLLER_AXIS_INVALID) continue;
      const double raw = SDL_GameControllerGetAxis(m.pad, m.axes[s]) / 32767.0;
      const AxisBinding& b = m.mapping.axes[s];
      stick[s] = std::clamp(stick[s] + b.sign * ShapeAxis(raw, b.shaping), -1.0, 1.0);
    }
  }
  const bool pad_e_stop = m.Pressed(m.mapping.e_stop);
  const bool pad_tie = m.Pressed(m.mapping.tie);
  const bool pad_release = m.Pressed(m.mapping.release);
  if (pad_e_stop && !m.previous_e_stop) m.e_stop = !m.e_stop;
  if (pad_tie && !m.previous_tie) input->tie = true;
  if (pad_release && !m.previous_release) input->release = true;
  m.previous_e_stop = pad_e_stop;
  m.previous_tie = pad_tie;
  m.previous_release = pad_release;

  input->sticks.travel_forward = stick[kTravelForward];
  input->sticks.slew_left = stick[kSlewLeft];
  input->sticks.boom_up = stick[kBoomUp];
  input->sticks.hoist_up = stick[kHoistUp];
  input->dead_man = keys[SDL_SCANCODE_SPACE] != 0 || m.Pressed(m.mapping.dead_man);
  input->e_stop = m.e_stop;
  return !quit;
}

void WindowFrontEnd::Draw(const FrameView& view) {
  Impl& m = *impl_;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  ImGui::NewFrame();
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  DrawPanels(view, size.x, size.y);
  ImGui::Render();
  int width = 0, height = 0;
  SDL_GL_GetDrawableSize(m.window, &width, &height);
  m.gl.Viewport(0, 0, width, height);
  m.gl.ClearColor(0.08f, 0.09f, 0.11f, 1.0f);
  m.gl.Clear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  m.Capture(width, height);
  SDL_GL_SwapWindow(m.window);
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
