// render-proc's command line. Parameters and defaults:
//   --roster FILE --key FILE  the session roster and this renderer's key (live input: required;
//                            every packet is verified, the heartbeat signed). With --log, a
//                            roster alone verifies the recorded envelopes.
//   --lcm-url URL            LCM provider URL; default the roster's (ttl above 1 is refused)
//   --log FILE               replay an lcm-logger file by sim time instead of listening
//   --replay                 listen to a rig-replay (default URL udpm://239.255.76.68:7668?ttl=0):
//                            read only (no --key, no heartbeat); with --roster the recorded
//                            signatures are checked (not their age); a state earlier than the
//                            newest is a seek or a loop (the view jumps there)
//   --screenshot FILE.png    render the state at --at, write a PNG, exit 0
//   --at SIM_SECONDS         sim time of the screenshot (required with --screenshot)
//   --timeout-s S            give up on a screenshot or bench start after S s wall time (30)
//   --bench SECONDS          render as fast as possible for that long, print one JSON line
//   --bench-times FILE       with --bench: also write every frame time (s), one per line
//   --frame-log FILE         one line per presented frame (render/frame_log.h): steady-clock
//                            (CLOCK_MONOTONIC) us right after the swap returned (plus glFinish),
//                            then the sim utime of the newest world state the frame drew, the
//                            sim utime it was sampled at, that state's epoch and step (-1
//                            before the first state), and the steady-clock us at which the
//                            frame began; for input-to-pixel latency
//                            (bench/pixel_latency_bench.sh). Not with --screenshot.
//   --width 1280 --height 720  framebuffer / window size in pixels
//   --headless               EGL surfaceless context + FBO; otherwise an SDL2 window
//   --camera MODE            orbit | cab-main | cab-tail | hook-main | hook-tail | free (orbit)
//   --orbit-distance M       orbit camera distance from the site centre; 0 = fit the site (0)
//   --orbit-yaw-deg DEG      orbit azimuth seen from the centre, from +x, CCW (-120)
//   --orbit-pitch-deg DEG    orbit elevation (20)
//   --ibeam-distance M       chunks farther than this are drawn as boxes, not I-beams (75)
//   --ibeam-above-px PX      ... and so are chunks whose thickest section would span fewer
//                            than PX pixels on screen (5)
//   --line-below-px PX       chunks whose sections would be thinner than PX pixels are drawn as
//                            one line per member, as wide as the section looks; 0 = never (5)
//   --chunk-members N        most steel members per culling chunk; 0 = a 64th of the members,
//                            32 to 200 (render/scene_cache.h AutoChunkMembers) (0)
//   --speed X                replay speed, sim seconds per wall second (1)
//   --max-fps N              windowed: at most N frames per second (60; 0 = as fast as it can),
//                            so that three renderers leave the physics and consoles their CPU
//   --title TEXT             window title (render-proc); the launcher names station and camera
//   --window-pos X,Y         window's top-left corner on the screen, pixels (default: SDL's)
//   --station NAME           the station this renderer serves, shown in the HUD (none)
//   --no-hud                 no heads-up overlay (render/hud.h: station, camera, sim time,
//                            loads and LMI, alarms, nearest obstacle, paused banner); drawn by
//                            default, screenshots included
#pragma once

#include <string>

#include "render/camera.h"

namespace rig::render {

struct Options {
  std::string lcm_url;
  std::string roster_file;
  std::string key_file;
  std::string log_file;
  bool replay = false;  // --replay: fed by rig-replay
  std::string screenshot_file;
  double at_s = -1.0;  // < 0: not given
  double timeout_s = 30.0;
  double bench_s = 0.0;  // 0: no benchmark
  std::string bench_times_file;
  std::string frame_log_file;  // empty: no frame log
  int width = 1280;
  int height = 720;
  bool headless = false;
  CameraMode camera = CameraMode::kOrbit;
  OrbitSettings orbit;
  float ibeam_distance_m = 75.0f;
  float ibeam_above_px = 5.0f;
  float line_below_px = 5.0f;
  int chunk_members = 0;  // 0: automatic
  double speed = 1.0;
  double max_fps = 60.0;  // windowed frame cap; 0 = none
  std::string title = "render-proc";
  int window_x = -1;  // -1: SDL chooses
  int window_y = -1;
  std::string station;  // empty: not named
  bool hud = true;
  bool help = false;
};

// Parses argv into *options. False with *error naming the flag, the value and the allowed
// range on anything unknown, missing or out of range.
bool ParseOptions(int argc, const char* const* argv, Options* options, std::string* error);

const char* UsageText();

}  // namespace rig::render
