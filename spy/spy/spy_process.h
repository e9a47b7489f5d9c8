// The spy (tools/rig_spy.py --stream) as a child process: started with posix_spawnp, its stdout
// and stderr on non-blocking pipes that Poll() drains without waiting, its end seen with
// waitpid(WNOHANG). Its stdin is /dev/null. One thread: the frame loop's.
//
// posix_spawnp rather than fork + exec: the window's process already has the GL driver's threads
// when the child starts, and a forked copy of it may only call async-signal-safe functions until
// exec. The price is no PR_SET_PDEATHSIG in the child: rig_spy.py --stream stops by itself when
// its stdout is closed or its parent process is gone, and Stop() (called by the destructor) ends it.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <deque>
#include <string>
#include <vector>

namespace rig::spy {

class SpyProcess {
 public:
  static constexpr size_t kStderrLines = 12;             // the last lines of stderr kept
  static constexpr size_t kStderrLineBytes = 400;        // each cut to this
  static constexpr size_t kMaxLineBytes = 64u << 20;     // a longer stdout line is dropped (counted)
  static constexpr size_t kReadPerPollBytes = 8u << 20;  // per pipe and Poll(): a flood cannot stall a frame

  SpyProcess() = default;
  SpyProcess(const SpyProcess&) = delete;
  SpyProcess& operator=(const SpyProcess&) = delete;
  ~SpyProcess() { Stop(); }

  // Starts argv[0] (found on PATH) with argv. False with *error (then finished() and the error
  // is the last stderr line: to the window it looks like a child that died at once).
  bool Start(const std::vector<std::string>& argv, std::string* error);

  // Reads what the pipes hold now, without waiting: each complete stdout line (without its '\n')
  // is appended to *lines; stderr's lines go to the tail. Then reaps the child if it ended.
  void Poll(std::vector<std::string>* lines);

  // SIGTERM, up to 2 s, then SIGKILL; reaped. Nothing if it is not running.
  void Stop();

  // True once the child ended (by itself: not by Stop) and both pipes are read to the end.
  bool finished() const { return reaped_ && !stopped_ && out_fd_ < 0 && err_fd_ < 0; }
  // "exited with status 1", "was killed by signal 9", "could not start"; "" while it runs.
  std::string ExitText() const;
  // Exit status 0 (by itself).
  bool exited_cleanly() const { return reaped_ && !start_failed_ && exit_code_ == 0 && exit_signal_ == 0; }
  pid_t pid() const { return pid_; }
  const std::deque<std::string>& stderr_tail() const { return err_tail_; }
  size_t dropped_lines() const { return dropped_lines_; }

 private:
  // Reads fd until it would block, EOF (closes it, *fd = -1) or the per-poll bound; appends to *buffer.
  void Drain(int* fd, std::string* buffer);
  void TakeStderrLine(const std::string& line);
  void Reap(bool wait);

  pid_t pid_ = -1;
  int out_fd_ = -1, err_fd_ = -1;
  std::string out_buffer_, err_buffer_;
  std::deque<std::string> err_tail_;
  size_t dropped_lines_ = 0;
  bool discarding_ = false;  // inside a stdout line past kMaxLineBytes
  bool reaped_ = false, stopped_ = false, start_failed_ = false;
  int exit_code_ = 0, exit_signal_ = 0;
  double reaped_at_s_ = 0.0;  // monotonic: pipes held open by a grandchild are given up 1 s after
};

}  // namespace rig::spy
