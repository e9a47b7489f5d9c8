#include "spy/spy_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

extern char** environ;

namespace rig::spy {
namespace {

double NowS() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// Printable ASCII only: nothing from a child's output reaches a terminal or the window raw.
std::string Printable(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    if (c >= ' ' && c <= '~') {
      out += static_cast<char>(c);
    } else if (c == '\t') {
      out += "    ";
    } else if (c != '\r') {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "\\x%02x", c);
      out += hex;
    }
  }
  return out;
}

}  // namespace

bool SpyProcess::Start(const std::vector<std::string>& argv, std::string* error) {
  int out_pipe[2] = {-1, -1}, err_pipe[2] = {-1, -1};
  const auto fail = [&](const std::string& what, int code) {
    *error = what + ": " + std::strerror(code);
    for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) {
      if (fd >= 0) close(fd);
    }
    out_fd_ = err_fd_ = -1;
    reaped_ = start_failed_ = true;
    TakeStderrLine(*error);
    return false;
  };
  if (argv.empty()) return fail("no command", EINVAL);
  if (pipe2(out_pipe, O_CLOEXEC) != 0 || pipe2(err_pipe, O_CLOEXEC) != 0) return fail("pipe", errno);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  // The child gets default signal handling (this process ignores SIGPIPE; a spy whose reader is
  // gone should see EPIPE as it would in a shell pipeline, and Python maps it to BrokenPipeError).
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int code = posix_spawnp(&pid_, args[0], &actions, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  close(out_pipe[1]);
  close(err_pipe[1]);
  out_pipe[1] = err_pipe[1] = -1;
  if (code != 0) {
    pid_ = -1;
    return fail("cannot run " + argv[0], code);
  }
  out_fd_ = out_pipe[0];
  err_fd_ = err_pipe[0];
  for (int fd : {out_fd_, err_fd_}) fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
  return true;
}

void SpyProcess::Drain(int* fd, std::string* buffer) {
  char chunk[65536];
  size_t taken = 0;
  while (*fd >= 0 && taken < kReadPerPollBytes) {
    const ssize_t n = read(*fd, chunk, sizeof(chunk));
    if (n > 0) {
      buffer->append(chunk, static_cast<size_t>(n));
      taken += static_cast<size_t>(n);
    } else if (n == 0 || (errno != EINTR && errno != EAGAIN && errno != EWOULDBLOCK)) {
      close(*fd);
      *fd = -1;
    } else if (errno != EINTR) {
      return;  // nothing more now
    }
  }
}

void SpyProcess::TakeStderrLine(const std::string& line) {
  std::string text = Printable(line);
  if (text.size() > kStderrLineBytes) text = text.substr(0, kStderrLineBytes) + " ...";
  err_tail_.push_back(text);
  while (err_tail_.size() > kStderrLines) err_tail_.pop_front();
}

void SpyProcess::Poll(std::vector<std::string>* lines) {
  if (out_fd_ >= 0) {
    Drain(&out_fd_, &out_buffer_);
    size_t begin = 0;
    for (size_t nl = out_buffer_.find('\n'); nl != std::string::npos; nl = out_buffer_.find('\n', begin)) {
      if (discarding_) {
        discarding_ = false;  // the end of the line that was too long
      } else {
        lines->emplace_back(out_buffer_, begin, nl - begin);
      }
      begin = nl + 1;
    }
    out_buffer_.erase(0, begin);
    if (out_buffer_.size() > kMaxLineBytes) {
      if (!discarding_) ++dropped_lines_;
      discarding_ = true;
      out_buffer_.clear();
    }
  }
  if (err_fd_ >= 0) {
    Drain(&err_fd_, &err_buffer_);
    size_t begin = 0;
    for (size_t nl = err_buffer_.find('\n'); nl != std::string::npos; nl = err_buffer_.find('\n', begin)) {
      TakeStderrLine(err_buffer_.substr(begin, nl - begin));
      begin = nl + 1;
    }
    err_buffer_.erase(0, begin);
    if (err_buffer_.size() > kStderrLineBytes * 4) {
      TakeStderrLine(err_buffer_);
      err_buffer_.clear();
    }
    if (err_fd_ < 0 && !err_buffer_.empty()) {  // a last line without its newline
      TakeStderrLine(err_buffer_);
      err_buffer_.clear();
    }
  }
  Reap(false);
  // A grandchild that kept the pipes open must not keep a dead spy looking alive.
  if (reaped_ && NowS() - reaped_at_s_ > 1.0) {
    for (int* fd : {&out_fd_, &err_fd_}) {
      if (*fd >= 0) close(*fd);
      *fd = -1;
    }
  }
}

void SpyProcess::Reap(bool wait) {
  if (pid_ < 0 || reaped_) return;
  int status = 0;
  const pid_t r = waitpid(pid_, &status, wait ? 0 : WNOHANG);
  if (r != pid_) return;
  reaped_ = true;
  reaped_at_s_ = NowS();
  exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 0;
  exit_signal_ = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
}

void SpyProcess::Stop() {
  if (pid_ >= 0 && !reaped_) {
    stopped_ = true;
    kill(pid_, SIGTERM);
    for (int i = 0; i < 200 && !reaped_; ++i) {  // 2 s
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      Reap(false);
    }
    if (!reaped_) {
      kill(pid_, SIGKILL);
      Reap(true);
    }
  }
  for (int* fd : {&out_fd_, &err_fd_}) {
    if (*fd >= 0) close(*fd);
    *fd = -1;
  }
}

std::string SpyProcess::ExitText() const {
  if (start_failed_) return "could not start";
  if (!reaped_) return "";
  if (exit_signal_ != 0)
    return "was killed by signal " + std::to_string(exit_signal_) + " (" + strsignal(exit_signal_) + ")";
  return "exited with status " + std::to_string(exit_code_);
}

}  // namespace rig::spy
