#include "render/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <SDL.h>

#include <cstdio>

#include "render/gl.h"

namespace rig::render {
namespace {

std::string EglErrorText(const char* what) {
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "%s failed (EGL error 0x%04x)", what, eglGetError());
  return buffer;
}

class HeadlessContext final : public GlContext {
 public:
  HeadlessContext(int width, int height) : width_(width), height_(height) {}
  ~HeadlessContext() override {
    if (context_ != EGL_NO_CONTEXT) {
      if (framebuffer_) {
        glDeleteFramebuffers(1, &framebuffer_);
        glDeleteRenderbuffers(2, renderbuffers_);
      }
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display_, context_);
    }
    if (display_ != EGL_NO_DISPLAY) {
      eglTerminate(display_);
    }
  }

  bool Create(std::string* error) {
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) {
      *error = "eglGetPlatformDisplayEXT is not available (EGL_EXT_platform_base)";
      return false;
    }
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) {
      *error = EglErrorText("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)");
      return false;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) {
      *error = EglErrorText("eglInitialize");
      display_ = EGL_NO_DISPLAY;
      return false;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
      *error = EglErrorText("eglBindAPI(EGL_OPENGL_API)");
      return false;
    }
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint config_count = 0;
    eglChooseConfig(display_, config_attributes, &config, 1, &config_count);
    const EGLint context_attributes[] = {
        EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    // No config is fine too (EGL_KHR_no_config_context): we never create a surface.
    context_ =
        eglCreateContext(display_, config_count > 0 ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, context_attributes);
    if (context_ == EGL_NO_CONTEXT) {
      *error = EglErrorText("eglCreateContext(OpenGL 3.3 core)");
      return false;
    }
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      *error = EglErrorText("eglMakeCurrent without a surface (EGL_KHR_surfaceless_context)");
      return false;
    }
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glGenRenderbuffers(2, renderbuffers_);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, renderbuffers_[1]);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      char buffer[80];
      std::snprintf(buffer, sizeof(buffer), "framebuffer %dx%d incomplete (0x%04x)", width_, height_, status);
      *error = buffer;
      return false;
    }
    return true;
  }

  int width() const override { return width_; }
  int height() const override { return height_; }
  bool headless() const override { return true; }
  void BeginFrame() override {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, width_, height_);
  }
  void EndFrame() override { glFlush(); }

 private:
  int width_;
  int height_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  GLuint framebuffer_ = 0;
  GLuint renderbuffers_[2] = {0, 0};
};

class WindowContext final : public GlContext {
 public:
  ~WindowContext() override {
    if (context_) {
      SDL_GL_DeleteContext(context_);
    }
    if (window_) {
      SDL_DestroyWindow(window_);
    }
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
  }

  bool Create(int width, int height, bool vsync, const WindowPlacement& placement, std::string* error) {
    if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
      *error = std::string("SDL_Init(video): ") + SDL_GetError();
      return false;
    }
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    const int x = placement.x >= 0 ? placement.x : static_cast<int>(SDL_WINDOWPOS_UNDEFINED);
    const int y = placement.y >= 0 ? placement.y : static_cast<int>(SDL_WINDOWPOS_UNDEFINED);
    window_ = SDL_CreateWindow(placement.title.c_str(), x, y, width, height, SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE);
    if (!window_) {
      *error = std::string("SDL_CreateWindow: ") + SDL_GetError();
      return false;
    }
    context_ = SDL_GL_CreateContext(window_);
    if (!context_) {
      *error = std::string("SDL_GL_CreateContext(OpenGL 3.3 core): ") + SDL_GetError();
      return false;
    }
    SDL_GL_SetSwapInterval(vsync ? 1 : 0);
    return true;
  }

  int width() const override {
    int w = 0, h = 0;
    SDL_GL_GetDrawableSize(window_, &w, &h);
    return w;
  }
  int height() const override {
    int w = 0, h = 0;
    SDL_GL_GetDrawableSize(window_, &w, &h);
    return h;
  }
  bool headless() const override { return false; }
  void BeginFrame() override {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width(), height());
  }
  void EndFrame() override { SDL_GL_SwapWindow(window_); }

  void PollInput(InputEvents* events) override {
    *events = InputEvents();
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      switch (e.type) {
        case SDL_QUIT:
          events->quit = true;
          break;
        case SDL_KEYDOWN: {
          const SDL_Keycode key = e.key.keysym.sym;
          if (key == SDLK_ESCAPE) {
            events->quit = true;
          }
          if (key == SDLK_o) events->look_centre = true;
          if (key >= SDLK_1 && key <= SDLK_7) {
            events->select_camera = static_cast<int>(key - SDLK_1);
          }
          break;
        }
        case SDL_MOUSEMOTION:
          if (e.motion.state & SDL_BUTTON_LMASK) {
            events->drag_dx_px += static_cast<float>(e.motion.xrel);
            events->drag_dy_px += static_cast<float>(e.motion.yrel);
          }
          break;
        case SDL_MOUSEWHEEL:
          events->wheel += static_cast<float>(e.wheel.y);
          break;
        default:
          break;
      }
    }
    const Uint8* keys = SDL_GetKeyboardState(nullptr);
    events->move_forward = static_cast<float>(keys[SDL_SCANCODE_W] - keys[SDL_SCANCODE_S]);
    events->move_right = static_cast<float>(keys[SDL_SCANCODE_D] - keys[SDL_SCANCODE_A]);
    events->move_up = static_cast<float>(keys[SDL_SCANCODE_E] - keys[SDL_SCANCODE_Q]);
    events->look_left = static_cast<float>(keys[SDL_SCANCODE_J] - keys[SDL_SCANCODE_L]);
    events->look_up = static_cast<float>(keys[SDL_SCANCODE_I] - keys[SDL_SCANCODE_K]);
  }

 private:
  SDL_Window* window_ = nullptr;
  SDL_GLContext context_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> CreateHeadlessContext(int width, int height, std::string* error) {
  auto context = std::make_unique<HeadlessContext>(width, height);
  if (!context->Create(error)) {
    return nullptr;
  }
  return context;
}

std::unique_ptr<GlContext> CreateWindowContext(int width, int height, bool vsync, const WindowPlacement& placement,
                                               std::string* error) {
  auto context = std::make_unique<WindowContext>();
  if (!context->Create(width, height, vsync, placement, error)) {
    return nullptr;
  }
  return context;
}

}  // namespace rig::render
