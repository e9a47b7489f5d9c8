#include "render/frame_log.h"

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>

namespace rig::render {
namespace {

constexpr const char* kHeader = "# render-proc frame log v1: present_us state_utime render_utime epoch step start_us\n";
constexpr int kFields = 6;
constexpr size_t kMaxLineBytes = 256;  // a record is at most 6 x 20 digits and separators

}  // namespace

int64_t SteadyNowUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

FrameLogWriter::~FrameLogWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

bool FrameLogWriter::Open(const std::string& path, std::string* error) {
  if (file_ != nullptr) std::fclose(file_);
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) {
    *error = "--frame-log " + path + ": cannot create: " + std::strerror(errno);
    return false;
  }
  // Line buffered on our own storage: each record is one write(2), visible to a reader at once,
  // and stdio allocates nothing later.
  std::setvbuf(file_, buffer_, _IOLBF, kBufferBytes);
  if (std::fputs(kHeader, file_) < 0) {
    *error = "--frame-log " + path + ": cannot write: " + std::strerror(errno);
    std::fclose(file_);
    file_ = nullptr;
    return false;
  }
  return true;
}

void FrameLogWriter::Write(const FrameRecord& r) {
  if (file_ == nullptr) return;
  char line[kMaxLineBytes];
  const int n = std::snprintf(line, sizeof line, "%lld %lld %lld %lld %lld %lld\n",
                              static_cast<long long>(r.present_us), static_cast<long long>(r.state_utime),
                              static_cast<long long>(r.render_utime), static_cast<long long>(r.epoch),
                              static_cast<long long>(r.step), static_cast<long long>(r.start_us));
  if (n <= 0 || static_cast<size_t>(n) >= sizeof line || std::fwrite(line, 1, n, file_) != static_cast<size_t>(n)) {
    ++write_errors_;
    return;
  }
  ++records_;
}

bool ParseFrameRecord(const char* line, FrameRecord* record) {
  int64_t values[kFields];
  const char* p = line;
  for (int i = 0; i < kFields; ++i) {
    while (*p == ' ' || *p == '\t') ++p;
    if (*p == '\0' || *p == '\n' || *p == '#') return false;
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(p, &end, 10);
    if (end == p || errno == ERANGE || (*end != ' ' && *end != '\t' && *end != '\n' && *end != '\r' && *end != '\0')) {
      return false;
    }
    values[i] = v;
    p = end;
  }
  while (*p == ' ' || *p == '\t' || *p == '\r') ++p;
  if (*p != '\0' && *p != '\n') return false;  // more fields than the format has
  *record = {values[0], values[1], values[2], values[3], values[4], values[5]};
  return true;
}

bool ReadFrameLog(const std::string& path, std::vector<FrameRecord>* records, std::string* error) {
  records->clear();
  FILE* f = std::fopen(path.c_str(), "r");
  if (f == nullptr) {
    *error = "frame log " + path + ": cannot open: " + std::strerror(errno);
    return false;
  }
  char line[kMaxLineBytes];
  int64_t line_number = 0;
  bool ok = true;
  while (std::fgets(line, sizeof line, f) != nullptr) {
    ++line_number;
    const size_t length = std::strlen(line);
    if (length == 0 || line[length - 1] != '\n') {
      if (std::feof(f)) break;  // the line render-proc is writing now
      *error = "frame log " + path + ": line " + std::to_string(line_number) + " is longer than " +
               std::to_string(kMaxLineBytes - 1) + " characters";
      ok = false;
      break;
    }
    const char* p = line;
    while (*p == ' ' || *p == '\t') ++p;
    if (*p == '#' || *p == '\n' || *p == '\r') continue;
    FrameRecord record;
    if (!ParseFrameRecord(line, &record)) {
      *error = "frame log " + path + ": line " + std::to_string(line_number) +
               " is not 'present_us state_utime render_utime epoch step start_us': " + std::string(line, length - 1);
      ok = false;
      break;
    }
    records->push_back(record);
  }
  std::fclose(f);
  return ok;
}

}  // namespace rig::render
