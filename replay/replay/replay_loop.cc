#include "replay/replay_loop.h"

#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "transport/channels.h"

namespace rig::replay {

int64_t ReplayLoop::NowUs() const {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

bool ReplayLoop::Start(const Options& options, std::string* error) {
  options_ = options;
  if (!player_.Open(options.log_file, error)) return false;
  const LogIndex& index = player_.index();
  std::fprintf(stderr, "rig-replay: %s: %lld events over %s, %zu world states (sim %.2f s to %.2f s), %zu markers\n",
               options.log_file.c_str(), static_cast<long long>(index.events), SessionClock(index.duration_s()).c_str(),
               index.states.size(), index.states.empty() ? 0.0 : index.states.front().sim_us * 1e-6,
               index.states.empty() ? 0.0 : index.states.back().sim_us * 1e-6, index.markers.size());
  if (index.damaged()) {
    std::fprintf(stderr, "rig-replay: WARNING: only %lld of %lld bytes are readable events (damaged or cut short): "
                 "playing the readable part\n", static_cast<long long>(index.readable_bytes),
                 static_cast<long long>(index.file_bytes));
  }
  const std::string url = options.lcm_url.empty() ? transport::kReplayLcmUrl : options.lcm_url;
  lcm_ = std::make_unique<lcm::LCM>(url);
  if (!lcm_->good()) return *error = "cannot open LCM at " + url, false;
  sink_ = [this](const lcm::LogEvent& e) {
    if (lcm_->publish(e.channel, e.data, static_cast<unsigned int>(e.datalen)) != 0 && publish_failures_++ % 100 == 0) {
      std::fprintf(stderr, "rig-replay: publishing on '%s' failed (%lld failures)\n", e.channel.c_str(),
                   static_cast<long long>(publish_failures_));
    }
  };
  std::fprintf(stderr, "rig-replay: publishing on %s\n", url.c_str());
  const int64_t now = NowUs();
  start_wall_us_ = now;
  player_.set_channels(options.channels);
  player_.SetSpeed(options.speed, now);
  if (options.loop && !player_.SetLoopSim(options.loop_begin_s, options.loop_end_s, error)) return false;
  const auto outside_loop = [&](double t) { return t >= 0.0 && (t < options.loop_begin_s || t > options.loop_end_s); };
  if (options.loop && outside_loop(options.until_s)) {
    return *error = "--until is outside the --loop range: it would never be reached", false;
  }
  if (options.loop && outside_loop(options.start_s)) return *error = "--start is outside the --loop range", false;
  if (options.start_s >= 0.0 && !player_.SeekSim(options.start_s, now, sink_, error)) return false;
  if (options.loop && options.start_s < 0.0) player_.SeekLog(player_.playhead().loop_begin(), now, sink_);
  if (!options.paused) player_.Play(now);
  stdin_open_ = options.read_stdin;
  status_on_tty_ = isatty(STDERR_FILENO) != 0;
  if (stdin_open_ && isatty(STDIN_FILENO)) std::fprintf(stderr, "%s\n", kCommandHelp);
  return true;
}

CommandResult ReplayLoop::Command(const std::string& line) {
  CommandResult r = RunCommand(line, &player_, NowUs(), sink_);
  if (!r.reply.empty()) std::fprintf(stderr, "%srig-replay: %s\n", status_on_tty_ ? "\r\033[K" : "", r.reply.c_str());
  if (r.quit) quit_ = true;
  return r;
}

void ReplayLoop::ReadStdin() {
  while (stdin_open_) {
    pollfd p{STDIN_FILENO, POLLIN, 0};
    if (poll(&p, 1, 0) <= 0) return;
    char buffer[512];
    const ssize_t n = read(STDIN_FILENO, buffer, sizeof(buffer));
    if (n <= 0) {
      stdin_open_ = false;  // end of input: keep playing
      return;
    }
    stdin_buffer_.append(buffer, static_cast<size_t>(n));
    for (size_t eol; (eol = stdin_buffer_.find('\n')) != std::string::npos;) {
      const std::string line = stdin_buffer_.substr(0, eol);
      stdin_buffer_.erase(0, eol + 1);
      Command(line);
    }
  }
}

void ReplayLoop::PrintStatus(bool force) {
  const int64_t now = NowUs();
  const int64_t period_us = status_on_tty_ ? 250000 : 5000000;
  if (!force && now - last_status_us_ < period_us) return;
  last_status_us_ = now;
  const std::string line = StatusLine(player_, now);
  if (status_on_tty_) {
    std::fprintf(stderr, "\r\033[K%s", line.c_str());
  } else {
    std::fprintf(stderr, "rig-replay: %s\n", line.c_str());
  }
}

bool ReplayLoop::Tick() {
  ReadStdin();
  const int64_t now = NowUs();
  player_.Update(now, sink_);
  if (player_.at_end() && player_.playhead().playing() && !player_.playhead().looping() && !options_.exit_at_end) {
    player_.Pause(now);
    Command("status");
    std::fprintf(stderr, "rig-replay: end of the log: paused (seek, goto or quit)\n");
  }
  PrintStatus(false);
  const char* why = nullptr;
  if (quit_) why = "quit";
  if (options_.until_s >= 0.0 && player_.sim_s(now) >= options_.until_s) why = "reached --until";
  if (options_.exit_at_end && player_.at_end() && !player_.playhead().looping()) why = "end of the log";
  if (options_.duration_s > 0.0 && now - start_wall_us_ >= static_cast<int64_t>(options_.duration_s * 1e6)) {
    why = "--duration-s is over";
  }
  if (why == nullptr) return true;
  if (status_on_tty_) std::fprintf(stderr, "\n");
  std::fprintf(stderr, "rig-replay: %s: %lld messages published, at sim %.3f s\n", why,
               static_cast<long long>(player_.handed_out()), player_.sim_s(now));
  return false;
}

}  // namespace rig::replay
