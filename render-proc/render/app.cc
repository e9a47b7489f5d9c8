#include "render/app.h"

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "render/camera.h"
#include "render/crane_mesh.h"
#include "render/frame_log.h"
#include "render/gl.h"
#include "render/gl_context.h"
#include "render/hud.h"
#include "render/hud_overlay.h"
#include "transport/publisher.h"
#include "render/lcm_input.h"
#include "render/log_player.h"
#include "render/renderer.h"
#include "render/scene_cache.h"
#include "render/screenshot.h"
#include "render/site_feed.h"

namespace rig::render {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
int64_t ToUtime(double seconds) { return static_cast<int64_t>(std::llround(seconds * 1e6)); }

// User + system CPU seconds of the whole process (all llvmpipe threads), for benchmarks: on a
// shared machine CPU time per frame varies much less than wall time per frame.
double ProcessCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

constexpr int kExitSetup = 1;
constexpr int kExitNotReached = 2;
constexpr int kBenchWarmupFrames = 20;  // llvmpipe compiles shaders on first use
constexpr float kOrbitDragRad_px = 0.005f;
constexpr float kFreeSpeed_m_s = 25.0f;

struct Session {
  Options options;
  SiteFeed feed;
  bool replay = false;
  LogPlayer log;
  LcmInput live;
  std::unique_ptr<GlContext> context;
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<HudOverlay> hud;  // null with --no-hud
  int uploaded_generation = 0;
  RenderState sampled;
  Highlights highlights;
  DynamicGeometry dynamic;
  CameraMode camera = CameraMode::kOrbit;
  OrbitSettings orbit;
  FreeCamera free_camera;
  CabLook cab_look;  // the operator's head in the cab (look-around keys, mouse)
  RenderStats stats;
  std::optional<int64_t> frame_due_utime;  // WaitForNextFrame: the sim time the next frame is due to show
};

void SyncScene(Session* s) {
  const SceneAssembler& scene = s->feed.scene();
  if (scene.generation() == s->uploaded_generation) {
    return;
  }
  StaticSceneMesh mesh;
  BuildStaticSceneMesh(scene.site(), scene.members(), AutoChunkMembers(s->options.chunk_members, scene.members().size()),
                       &mesh);
  s->renderer->UploadStatic(mesh);
  s->uploaded_generation = scene.generation();
  std::fprintf(stderr,
               "render-proc: scene %016llx: %zu steel members in %zu chunks (%zu I-beam / %zu box "
               "triangles), %zu cranes, %lld members dropped\n",
               static_cast<unsigned long long>(scene.scene_hash()), scene.members().size(), mesh.chunks.size(),
               mesh.ibeam.triangle_count(), mesh.box.triangle_count(), scene.site().cranes.size(),
               static_cast<long long>(scene.dropped_members()));
}

// The HUD over the frame just drawn, from the newest world state (before the first one: the
// title and a line saying so).
void DrawHud(Session* s, const CameraPose& pose, double dt_s) {
  HudLines lines = HudOf(s->feed.latest_world(), CameraCraneIndex(s->camera), s->options.station, s->camera);
  lines.wind_on_screen_rad = lines.wind_toward_rad - std::atan2(pose.forward.y(), pose.forward.x());
  if (s->feed.replay()) lines.title += " - REPLAY";  // a recorded session, not the lift now
  if (!s->feed.has_world()) {
    lines.sim_time = {"no world_state yet", HudTone::kWarning};
  }
  s->hud->Draw(lines, s->context->width(), s->context->height(), dt_s);
}

// dt_s: wall seconds since the previous frame (0 for a single frame), for the HUD.
void DrawFrame(Session* s, const RenderState& state, double dt_s) {
  const SiteInfo& site = s->feed.scene().site();
  CollectHighlights(state, site, &s->highlights);
  BuildDynamicGeometry(site, s->feed.scene().members(), state, s->highlights, &s->dynamic);
  const CameraPose pose = ComputeCameraPose(s->camera, s->orbit, s->free_camera, site, state, s->cab_look);
  s->context->BeginFrame();
  FrameView view;
  view.eye_m = pose.eye_m;
  view.viewport_height_px = s->context->height();
  view.view = LookAtMatrix(pose.eye_m, pose.forward, pose.up);
  const float aspect = static_cast<float>(s->context->width()) / static_cast<float>(std::max(1, s->context->height()));
  view.projection = PerspectiveMatrix(pose.fov_y_rad, aspect, pose.near_m, pose.far_m);
  s->renderer->Draw(view, s->dynamic, &s->stats);
  if (s->hud) {
    DrawHud(s, pose, dt_s);
  }
}

bool Setup(Session* s) {
  std::string error;
  transport::SessionIdentity identity;
  try {
    if (!s->options.key_file.empty()) {
      identity = transport::LoadSessionIdentity(s->options.roster_file, s->options.key_file);
    } else if (!s->options.roster_file.empty()) {
      identity.roster = std::make_shared<const transport::Roster>(transport::LoadRoster(s->options.roster_file));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render-proc: %s\n", e.what());
    return false;
  }
  if (!s->options.log_file.empty()) {
    s->replay = true;
    if (!s->log.Open(s->options.log_file, &error)) {
      std::fprintf(stderr, "render-proc: %s\n", error.c_str());
      return false;
    }
    if (identity.roster != nullptr) {
      s->feed.set_verifier(
          std::make_shared<transport::Verifier>(*identity.roster, transport::RecordedLogSettings()));
    } else {
      std::fprintf(stderr, "render-proc: replaying %s without its roster: signatures are not checked\n",
                   s->options.log_file.c_str());
    }
  } else if (s->options.replay) {
    if (!s->live.StartReplay(s->options.lcm_url, identity.roster.get(), &s->feed, &error)) {
      std::fprintf(stderr, "render-proc: %s\n", error.c_str());
      return false;
    }
    if (identity.roster == nullptr) {
      std::fprintf(stderr, "render-proc: --replay without --roster: signatures are not checked\n");
    }
  } else if (!s->live.Start(s->options.lcm_url, identity, &s->feed, &error)) {
    std::fprintf(stderr, "render-proc: %s\n", error.c_str());
    return false;
  }
  const Options& o = s->options;
  s->context = o.headless ? CreateHeadlessContext(o.width, o.height, &error)
                          : CreateWindowContext(o.width, o.height, o.bench_s <= 0.0, {o.title, o.window_x, o.window_y},
                                                &error);
  if (!s->context) {
    std::fprintf(stderr, "render-proc: no OpenGL 3.3 core context: %s\n", error.c_str());
    return false;
  }
  RendererSettings settings;
  settings.ibeam_distance_m = o.ibeam_distance_m;
  settings.ibeam_above_px = o.ibeam_above_px;
  settings.line_below_px = o.line_below_px;
  s->renderer = std::make_unique<Renderer>(settings);
  if (!s->renderer->Initialize(&error)) {
    std::fprintf(stderr, "render-proc: %s\n", error.c_str());
    return false;
  }
  if (o.hud) {
    s->hud = std::make_unique<HudOverlay>();
    if (!s->hud->Initialize(s->context->height(), &error)) {
      std::fprintf(stderr, "render-proc: %s\n", error.c_str());
      return false;
    }
  }
  s->camera = o.camera;
  s->orbit = o.orbit;
  return true;
}

int RunScreenshot(Session* s) {
  const Options& o = s->options;
  const int64_t target = ToUtime(o.at_s);
  const Clock::time_point deadline = Clock::now() + std::chrono::microseconds(ToUtime(o.timeout_s));
  const StateInterpolator& states = s->feed.states();
  RenderState snapshot;
  if (s->replay) {
    s->log.AdvanceTo(target, &s->feed);
    if (!states.has_state() || states.latest_utime() < target) {
      std::fprintf(stderr, "render-proc: sim time %.3f s is never reached: log '%s' %s\n", o.at_s, o.log_file.c_str(),
                   states.has_state()
                       ? ("ends at sim time " + std::to_string(states.latest_utime() * 1e-6) + " s").c_str()
                       : "holds no world_state");
      return kExitNotReached;
    }
  } else {
    while (!states.has_state() || states.latest_utime() < target) {
      if (Clock::now() > deadline) {
        std::fprintf(stderr, "render-proc: sim time %.3f s not reached within --timeout-s %.1f: %s\n", o.at_s,
                     o.timeout_s,
                     states.has_state()
                         ? ("latest world_state at " + std::to_string(states.latest_utime() * 1e-6) + " s").c_str()
                         : "no world_state received");
        return kExitNotReached;
      }
      s->live.Poll(20);
      s->live.MaybePublishHeartbeat(0.0, s->feed.rejected_packets());
    }
  }
  if (states.previous_utime() > target) {
    std::fprintf(stderr, "render-proc: sim time %.3f s already passed: first world_state at %.3f s\n", o.at_s,
                 states.previous_utime() * 1e-6);
    return kExitNotReached;
  }
  states.Sample(target, &snapshot);
  // The state is taken; finish the scene if its chunks are still on the way.
  s->feed.set_accept_states(false);
  if (s->replay) {
    s->log.ReadUntilSceneComplete(&s->feed);
  } else {
    while (!s->feed.scene().complete() && Clock::now() < deadline) {
      s->live.Poll(20);
      s->live.MaybePublishHeartbeat(0.0, s->feed.rejected_packets());
    }
  }
  if (!s->feed.scene().complete()) {
    std::fprintf(stderr, "render-proc: no complete scene_description %s\n",
                 s->replay ? ("in log '" + o.log_file + "'").c_str()
                           : ("within --timeout-s " + std::to_string(o.timeout_s)).c_str());
    return kExitNotReached;
  }
  SyncScene(s);
  DrawFrame(s, snapshot, 0.0);
  std::vector<uint8_t> rgb;
  ReadPixelsTopDown(s->context->width(), s->context->height(), &rgb);
  std::string error;
  if (!WritePng(o.screenshot_file, s->context->width(), s->context->height(), rgb, &error)) {
    std::fprintf(stderr, "render-proc: %s\n", error.c_str());
    return kExitSetup;
  }
  std::fprintf(stderr, "render-proc: wrote %s (%dx%d, camera %s) at sim time %.3f s, %lld triangles\n",
               o.screenshot_file.c_str(), s->context->width(), s->context->height(), CameraModeName(s->camera),
               snapshot.utime * 1e-6, static_cast<long long>(s->stats.triangles));
  return 0;
}

void ApplyInput(Session* s, const InputEvents& in, double dt_s) {
  if (in.select_camera >= 0 && in.select_camera <= static_cast<int>(CameraMode::kSetDown)) {
    const CameraMode next = static_cast<CameraMode>(in.select_camera);
    if (next == CameraMode::kFree && s->camera != CameraMode::kFree) {
      // Start flying from wherever the current camera is.
      const CameraPose pose =
          ComputeCameraPose(s->camera, s->orbit, s->free_camera, s->feed.scene().site(), s->sampled, s->cab_look);
      s->free_camera.position_m = pose.eye_m;
      s->free_camera.yaw_rad = std::atan2(pose.forward.y(), pose.forward.x());
      s->free_camera.pitch_rad = std::asin(std::clamp(pose.forward.z(), -1.0f, 1.0f));
    }
    s->camera = next;
  }
  const bool cab = s->camera == CameraMode::kCabMain || s->camera == CameraMode::kCabTail;
  if (in.look_centre) s->cab_look = CabLook();
  if (cab) {
    // Looking around from the cab: J/L and I/K held (1 rad/s), or dragging with the mouse.
    constexpr float kLookRate_rad_s = 1.0f;
    CabLook& l = s->cab_look;
    l.yaw_rad = std::clamp(l.yaw_rad + in.look_left * kLookRate_rad_s * static_cast<float>(dt_s) -
                               in.drag_dx_px * kOrbitDragRad_px, -3.0f, 3.0f);
    l.pitch_rad = std::clamp(l.pitch_rad + in.look_up * kLookRate_rad_s * static_cast<float>(dt_s) -
                                 in.drag_dy_px * kOrbitDragRad_px, -1.0f, 1.0f);
    return;
  }
  if (s->camera == CameraMode::kFree) {
    FreeCamera& f = s->free_camera;
    f.yaw_rad -= in.drag_dx_px * kOrbitDragRad_px;
    f.pitch_rad = std::clamp(f.pitch_rad - in.drag_dy_px * kOrbitDragRad_px, -1.5f, 1.5f);
    const Eigen::Vector3f forward(std::cos(f.pitch_rad) * std::cos(f.yaw_rad),
                                  std::cos(f.pitch_rad) * std::sin(f.yaw_rad), std::sin(f.pitch_rad));
    const Eigen::Vector3f right = forward.cross(Eigen::Vector3f::UnitZ()).normalized();
    const float step = kFreeSpeed_m_s * static_cast<float>(dt_s);
    f.position_m += step * (in.move_forward * forward + in.move_right * right + in.move_up * Eigen::Vector3f::UnitZ());
  } else {
    // Dragging orbits (whatever camera was active, it becomes the orbit camera).
    if (in.drag_dx_px != 0.0f || in.drag_dy_px != 0.0f || in.wheel != 0.0f) {
      if (s->orbit.distance_m <= 0.0f) {
        s->orbit.distance_m = FitOrbitDistance(s->feed.scene().site(), 0.96f);
      }
      s->camera = CameraMode::kOrbit;
    }
    s->orbit.yaw_rad -= in.drag_dx_px * kOrbitDragRad_px;
    s->orbit.pitch_rad = std::clamp(s->orbit.pitch_rad + in.drag_dy_px * kOrbitDragRad_px, -0.2f, 1.5f);
    if (in.wheel != 0.0f) {
      s->orbit.distance_m *= std::pow(0.9f, in.wheel);
    }
  }
}

// The frame cap. Replaying a log: the next frame starts one period after this one began.
// Listening: when a state that is due arrives (StateStartsFrame), but not before 3/4 of a period,
// and without one after 5/4 of a period: frames follow the states (a state is drawn when it comes,
// not up to a period later), and come at least at 4/5 of the cap while no state comes (the camera
// still moves). With 60 Hz states and the 60 fps default, one frame per state; where the cap is
// meant to skip states (the instructor's overview over 60 Hz states) every other one, a late frame
// made up by the next, so that the rate averages the cap (NextFrameDueUtime). Counting any new
// state instead started every such frame at 3/4 of the period: 30 fps were 36-38.
void WaitForNextFrame(Session* s, Clock::time_point frame_start, double max_fps) {
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / max_fps));
  if (s->replay) {
    std::this_thread::sleep_until(frame_start + period);
    return;
  }
  const StateInterpolator& states = s->feed.states();
  const bool had_drawn = states.has_state();
  const int64_t drawn_utime = states.latest_utime();
  if (had_drawn) {
    const double factor = UsableRealTimeFactor(s->feed.real_time_factor());  // physics' measured one
    s->frame_due_utime = NextFrameDueUtime(s->frame_due_utime, drawn_utime, ToUtime(factor / max_fps));
  }
  auto due_state = [&] {
    return states.has_state() && StateStartsFrame(had_drawn, drawn_utime, states.latest_utime(),
                                                  s->frame_due_utime.value_or(0), states.state_interval_us());
  };
  std::this_thread::sleep_until(frame_start + period * 3 / 4);
  for (int polls = 0; polls < 100; ++polls) {  // bounded: each poll waits for a packet or the deadline
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(frame_start + period * 5 / 4 - Clock::now());
    if (left.count() <= 0) return;
    s->live.Poll(static_cast<int>(left.count()));
    if (due_state()) return;
  }
}

// Frame times of a session, in 1 ms bins up to 1 s (fixed size: a long session allocates
// nothing), for the line render-proc prints at exit: frames, average rate, p50 / p99.
class FrameStats {
 public:
  void Add(double frame_s) {
    if (frame_s <= 0.0) return;
    ++bins_[std::min<size_t>(kBins - 1, static_cast<size_t>(frame_s * 1e3))];
    ++frames_;
  }
  // The frame time (ms) below which fraction q of the frames were.
  double QuantileMs(double q) const {
    int64_t seen = 0;
    for (size_t b = 0; b < kBins; ++b) {
      seen += bins_[b];
      if (seen >= q * static_cast<double>(frames_)) return static_cast<double>(b) + 0.5;
    }
    return static_cast<double>(kBins);
  }
  int64_t frames() const { return frames_; }

 private:
  static constexpr size_t kBins = 1000;
  std::array<int64_t, kBins> bins_{};
  int64_t frames_ = 0;
};

// Frame completion times, measured like a swap chain two frames deep: after submitting frame
// n we wait for frame n-1 to finish. (Rejected: glFinish per frame, which idles the
// rasteriser threads while the main thread builds the next frame, so it under-reports what a
// window would show.)
class FrameClock {
 public:
  ~FrameClock() {
    if (pending_) {
      glDeleteSync(pending_);
    }
  }
  // Call after EndFrame. Returns the seconds since the previous completed frame (0 at first).
  double FrameDone() {
    GLsync fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    glFlush();
    double dt = 0.0;
    if (pending_) {
      glClientWaitSync(pending_, GL_SYNC_FLUSH_COMMANDS_BIT, 2000000000ull);
      glDeleteSync(pending_);
      const Clock::time_point now = Clock::now();
      if (last_.time_since_epoch().count() != 0) {
        dt = Seconds(now - last_);
      }
      last_ = now;
    }
    pending_ = fence;
    return dt;
  }

 private:
  GLsync pending_ = nullptr;
  Clock::time_point last_{};
};

void PrintBench(const Session& s, const std::vector<double>& frame_s, double wall_s, double cpu_s, double triangles_sum,
                double chunks_drawn_sum, double ibeam_chunks_sum, double line_chunks_sum) {
  std::vector<double> sorted = frame_s;
  std::sort(sorted.begin(), sorted.end());
  const size_t n = sorted.size();
  // 1 % low: the mean frame time of the slowest 1 % of frames, as a rate.
  const size_t worst = std::max<size_t>(1, n / 100);
  double worst_sum = 0.0;
  for (size_t i = n - worst; i < n; ++i) {
    worst_sum += sorted[i];
  }
  const double avg_fps = n > 0 ? n / wall_s : 0.0;
  const double low_fps = n > 0 ? worst / worst_sum : 0.0;
  const double median_ms = n > 0 ? 1e3 * sorted[n / 2] : 0.0;
  std::printf(
      "{\"bench_s\":%.2f,\"frames\":%zu,\"avg_fps\":%.1f,\"low_1pct_fps\":%.1f,"
      "\"median_frame_ms\":%.2f,\"cpu_ms_per_frame\":%.2f,\"width\":%d,\"height\":%d,\"elements\":%zu,\"chunks\":%d,"
      "\"avg_chunks_drawn\":%.1f,\"avg_ibeam_chunks\":%.1f,\"avg_line_chunks\":%.1f,\"avg_triangles\":%.0f,"
      "\"camera\":\"%s\"}\n",
      wall_s, n, avg_fps, low_fps, median_ms, n ? 1e3 * cpu_s / n : 0.0, s.context->width(), s.context->height(),
      s.feed.scene().members().size(), s.stats.chunks_total, n ? chunks_drawn_sum / n : 0.0,
      n ? ibeam_chunks_sum / n : 0.0, n ? line_chunks_sum / n : 0.0, n ? triangles_sum / n : 0.0,
      CameraModeName(s.camera));
  std::fflush(stdout);
}

int RunLoop(Session* s) {
  const Options& o = s->options;
  const bool bench = o.bench_s > 0.0;
  const StateInterpolator& states = s->feed.states();
  // A benchmark starts once there is something to draw.
  if (bench) {
    const Clock::time_point deadline = Clock::now() + std::chrono::microseconds(ToUtime(o.timeout_s));
    while (!(s->feed.scene().complete() && states.has_state())) {
      if (Clock::now() > deadline || (s->replay && s->log.ended())) {
        std::fprintf(stderr, "render-proc: --bench: no complete scene and world_state %s\n",
                     s->replay ? "in the log" : "within --timeout-s");
        return kExitNotReached;
      }
      if (s->replay) {
        s->log.AdvanceTo(INT64_MIN, &s->feed);
        s->log.ReadUntilSceneComplete(&s->feed);
      } else {
        s->live.Poll(20);
      }
    }
  }
  Clock::time_point replay_start_wall = Clock::now();
  int64_t replay_start_utime = 0;
  bool replay_clock_set = false;
  FrameClock frame_clock;
  FrameLogWriter frame_log;  // --frame-log: which world state each presented frame showed
  if (!o.frame_log_file.empty()) {
    std::string error;
    if (!frame_log.Open(o.frame_log_file, &error)) {
      std::fprintf(stderr, "render-proc: %s\n", error.c_str());
      return kExitSetup;
    }
  }
  std::vector<double> frame_s;
  frame_s.reserve(bench ? static_cast<size_t>(o.bench_s * 2000) : 0);
  double triangles_sum = 0, chunks_sum = 0, ibeam_sum = 0, line_sum = 0;
  int frame = 0;
  Clock::time_point bench_start{};
  double bench_cpu_start_s = 0.0;
  Clock::time_point last_frame = Clock::now();
  const Clock::time_point loop_start = last_frame;
  double rate_hz = 0.0;
  FrameStats stats;
  for (;; ++frame) {
    const Clock::time_point now = Clock::now();
    const double dt_s = Seconds(now - last_frame);
    last_frame = now;
    if (dt_s > 0.0) {
      rate_hz = 0.95 * rate_hz + 0.05 / dt_s;
    }
    InputEvents input;
    s->context->PollInput(&input);
    if (input.quit) {
      break;
    }
    ApplyInput(s, input, dt_s);

    int64_t render_utime = 0;
    if (s->replay) {
      if (!replay_clock_set) {
        s->log.AdvanceTo(INT64_MIN, &s->feed);
        replay_start_utime = states.latest_utime();
        replay_start_wall = now;
        replay_clock_set = states.has_state();
      }
      render_utime = replay_start_utime + ToUtime(Seconds(now - replay_start_wall) * o.speed);
      if (!s->log.AdvanceTo(render_utime, &s->feed) && states.latest_utime() < render_utime) {
        if (bench) {  // loop the replay so that the benchmark keeps moving
          std::string error;
          s->log.Rewind(&error);
          s->feed.mutable_states().Reset();
          if (s->feed.verifier() != nullptr) s->feed.verifier()->ForgetCounters();
          replay_clock_set = false;
        } else if (s->context->headless()) {
          break;  // a headless replay without a screenshot ends with the log
        }
      }
    } else {
      s->live.Poll(0);
      s->live.MaybePublishHeartbeat(rate_hz, s->feed.rejected_packets());
      const double since_s = Seconds(now - s->feed.latest_state_arrival());
      render_utime =
          LiveRenderTime(states.latest_utime(), states.state_interval_us(), since_s, s->feed.real_time_factor());
    }
    SyncScene(s);
    if (!states.Sample(render_utime, &s->sampled)) {
      s->sampled = RenderState();
    }
    DrawFrame(s, s->sampled, dt_s);
    s->context->EndFrame();
    if (frame_log.is_open()) {
      // The swap returned (llvmpipe's waits for the rasteriser before handing the image to X);
      // glFinish covers drivers that queue the swap, so present_us is when the pixels were out.
      glFinish();
      FrameRecord record;
      record.present_us = SteadyNowUs();
      record.start_us = std::chrono::duration_cast<std::chrono::microseconds>(now.time_since_epoch()).count();
      if (states.has_state() && s->sampled.valid) {
        record.state_utime = states.latest_utime();
        record.render_utime = s->sampled.utime;
        const crane_msgs::lcmt_world_state& world = s->feed.latest_world();
        if (s->feed.has_world() && world.utime == states.latest_utime()) {
          record.epoch = world.epoch;
          record.step = world.step;
        }
      }
      frame_log.Write(record);
    }
    const double frame_time = frame_clock.FrameDone();
    if (frame > 0) stats.Add(frame_time);
    if (!bench) {
      if (s->context->headless()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(15));
      } else if (o.max_fps > 0.0) {
        WaitForNextFrame(s, now, o.max_fps);
      }
      continue;
    }
    if (frame == kBenchWarmupFrames) {
      bench_start = Clock::now();
      bench_cpu_start_s = ProcessCpuSeconds();
    }
    if (frame > kBenchWarmupFrames) {
      frame_s.push_back(frame_time);
      triangles_sum += static_cast<double>(s->stats.triangles);
      chunks_sum += s->stats.chunks_drawn;
      ibeam_sum += s->stats.chunks_ibeam;
      line_sum += s->stats.chunks_line;
      const double elapsed = Seconds(Clock::now() - bench_start);
      if (elapsed >= o.bench_s) {
        if (!o.bench_times_file.empty()) {
          if (FILE* f = std::fopen(o.bench_times_file.c_str(), "w")) {
            for (double t : frame_s) {
              std::fprintf(f, "%.6f\n", t);
            }
            std::fclose(f);
          }
        }
        PrintBench(*s, frame_s, elapsed, ProcessCpuSeconds() - bench_cpu_start_s, triangles_sum, chunks_sum, ibeam_sum,
                   line_sum);
        break;
      }
    }
  }
  if (frame_log.is_open()) {
    std::fprintf(stderr, "render-proc: frame log %s: %lld frames, %lld write errors\n", o.frame_log_file.c_str(),
                 static_cast<long long>(frame_log.records()), static_cast<long long>(frame_log.write_errors()));
  }
  if (!bench && stats.frames() > 0) {
    const double wall_s = Seconds(Clock::now() - loop_start);
    std::fprintf(stderr,
                 "render-proc: %lld frames in %.1f s (%dx%d, camera %s): %.1f fps on average, frame time p50 %.0f ms, "
                 "p99 %.0f ms\n",
                 static_cast<long long>(stats.frames()), wall_s, s->context->width(), s->context->height(),
                 CameraModeName(s->camera), static_cast<double>(stats.frames()) / std::max(1e-6, wall_s),
                 stats.QuantileMs(0.5), stats.QuantileMs(0.99));
  }
  return 0;
}

}  // namespace

int RunRenderProc(const Options& options) {
  Session session;
  session.options = options;
  if (!Setup(&session)) {
    return kExitSetup;
  }
  if (!options.screenshot_file.empty()) {
    return RunScreenshot(&session);
  }
  return RunLoop(&session);
}

}  // namespace rig::render
