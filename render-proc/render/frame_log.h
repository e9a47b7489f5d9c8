// render-proc's frame log (--frame-log FILE): one text line per presented frame saying when the
// frame reached the screen and which world state it drew, so that a benchmark can time an input
// all the way to the pixels (bench/latency_probe.cc, bench/pixel_latency_bench.sh).
//
// Format (text, one record per line, fields separated by one space; lines starting with '#' are
// comments; the first line names the fields):
//   present_us state_utime render_utime epoch step start_us
//     present_us    steady clock (CLOCK_MONOTONIC) microseconds right after the frame was
//                   handed to the display: the buffer swap returned and glFinish with it.
//                   Comparable across processes on one Linux machine.
//     state_utime   sim time (us) of the newest world state the interpolator held for this frame
//                   (the one it interpolates towards; drawn with weight > 0 unless the frame
//                   sampled exactly the previous state); -1 before the first world state
//     render_utime  sim time (us) the frame was sampled at (one state interval behind
//                   state_utime live, the playback clock in a replay); -1 before the first state
//     epoch, step   epoch and physics step of that newest world state (-1 before the first)
//     start_us      steady clock us when the frame began, just before it took the waiting
//                   packets (so present_us - start_us is the frame's input, draw and swap time)
//
// The writer allocates nothing per frame: the FILE's buffer is set once at Open, one record is
// formatted with snprintf into a fixed array and written with fwrite. The stream is line
// buffered, so a reader sees every complete line while render-proc still runs; a reader must
// ignore a last line without its '\n'.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace rig::render {

struct FrameRecord {
  int64_t present_us = 0;     // steady clock, us
  int64_t state_utime = -1;   // sim time, us
  int64_t render_utime = -1;  // sim time, us
  int64_t epoch = -1;
  int64_t step = -1;
  int64_t start_us = 0;  // steady clock, us
};

// Steady-clock (CLOCK_MONOTONIC) time in microseconds, the clock of present_us.
int64_t SteadyNowUs();

class FrameLogWriter {
 public:
  FrameLogWriter() = default;
  FrameLogWriter(const FrameLogWriter&) = delete;
  FrameLogWriter& operator=(const FrameLogWriter&) = delete;
  ~FrameLogWriter();

  // Creates (truncates) `path` and writes the header line. False with *error naming the file.
  bool Open(const std::string& path, std::string* error);
  bool is_open() const { return file_ != nullptr; }
  // Appends one line. Never allocates; a failed write is counted (write_errors()), not fatal.
  void Write(const FrameRecord& record);
  int64_t records() const { return records_; }
  int64_t write_errors() const { return write_errors_; }

 private:
  static constexpr size_t kBufferBytes = 4096;
  FILE* file_ = nullptr;
  char buffer_[kBufferBytes];
  int64_t records_ = 0;
  int64_t write_errors_ = 0;
};

// Parses one record line (without or with its '\n'). False for a comment, a blank line or
// anything malformed.
bool ParseFrameRecord(const char* line, FrameRecord* record);

// Reads every complete record of a frame log. False with *error if the file cannot be opened or
// a complete line is neither a comment nor a record (the line number is named); a last line
// without '\n' (render-proc still writing it) is skipped.
bool ReadFrameLog(const std::string& path, std::vector<FrameRecord>* records, std::string* error);

}  // namespace rig::render
