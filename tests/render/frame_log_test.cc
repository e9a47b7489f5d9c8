// render-proc's frame log (render/frame_log.h): the writer and reader agree, the reader refuses
// malformed lines naming them and skips a torn last line, and end to end render-proc --headless
// --frame-log writes one parseable line per frame of a make-test-log replay, timed on the same
// steady clock as this test, with the drawn world state's sim time.
#include "render/frame_log.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

using rig::render::FrameLogWriter;
using rig::render::FrameRecord;
using rig::render::ParseFrameRecord;
using rig::render::ReadFrameLog;

const std::string kOut = RENDER_TEST_OUT_DIR;
const std::string kTag = std::to_string(getpid());

void WriteText(const std::string& path, const std::string& text) {
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr) << path;
  std::fputs(text.c_str(), f);
  std::fclose(f);
}

TEST(FrameLogTest, WriterAndReaderRoundTrip) {
  const std::string path = kOut + "/frame_log_roundtrip_" + kTag + ".txt";
  {
    FrameLogWriter writer;
    std::string error;
    ASSERT_TRUE(writer.Open(path, &error)) << error;
    writer.Write({100, -1, -1, -1, -1, 90});
    writer.Write({116767, 16667, 0, 0, 16, 110000});
    writer.Write({9000000000123, 4999999999, 4999983332, 3, 4999999, 9000000000001});
    EXPECT_EQ(writer.records(), 3);
    EXPECT_EQ(writer.write_errors(), 0);
    // Line buffered: a reader sees every record while the writer is still open.
    std::vector<FrameRecord> seen;
    ASSERT_TRUE(ReadFrameLog(path, &seen, &error)) << error;
    EXPECT_EQ(seen.size(), 3u);
  }
  std::vector<FrameRecord> records;
  std::string error;
  ASSERT_TRUE(ReadFrameLog(path, &records, &error)) << error;
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0].present_us, 100);
  EXPECT_EQ(records[0].state_utime, -1);
  EXPECT_EQ(records[1].state_utime, 16667);
  EXPECT_EQ(records[1].render_utime, 0);
  EXPECT_EQ(records[2].present_us, 9000000000123);
  EXPECT_EQ(records[2].state_utime, 4999999999);
  EXPECT_EQ(records[2].render_utime, 4999983332);
  EXPECT_EQ(records[2].epoch, 3);
  EXPECT_EQ(records[2].step, 4999999);
  EXPECT_EQ(records[0].start_us, 90);
  EXPECT_EQ(records[2].start_us, 9000000000001);
  std::remove(path.c_str());
}

TEST(FrameLogTest, ParserRefusesMalformedLines) {
  FrameRecord r;
  EXPECT_TRUE(ParseFrameRecord("1 2 3 4 5 6\n", &r));
  EXPECT_EQ(r.start_us, 6);
  EXPECT_TRUE(ParseFrameRecord("1 2 3 4 5 6", &r));
  EXPECT_FALSE(ParseFrameRecord("1 2 3 4 5\n", &r));      // a field missing
  EXPECT_FALSE(ParseFrameRecord("1 2 3 4 5 6 7\n", &r));  // one too many
  EXPECT_FALSE(ParseFrameRecord("1 2 x 4 5 6\n", &r));
  EXPECT_FALSE(ParseFrameRecord("1 2 3.5 4 5 6\n", &r));
  EXPECT_FALSE(ParseFrameRecord("# comment\n", &r));
  EXPECT_FALSE(ParseFrameRecord("\n", &r));
  EXPECT_FALSE(ParseFrameRecord("99999999999999999999 2 3 4 5 6\n", &r));  // out of range

  const std::string path = kOut + "/frame_log_bad_" + kTag + ".txt";
  WriteText(path, "# header\n1 2 3 4 5 6\n1 2 oops 4 5 6\n");
  std::vector<FrameRecord> records;
  std::string error;
  EXPECT_FALSE(ReadFrameLog(path, &records, &error));
  EXPECT_NE(error.find("line 3"), std::string::npos) << error;
  EXPECT_NE(error.find("1 2 oops 4 5 6"), std::string::npos) << error;

  // A last line without '\n' is the one render-proc is writing: skipped, not an error.
  WriteText(path, "# header\n1 2 3 4 5 6\n6 7 8");
  ASSERT_TRUE(ReadFrameLog(path, &records, &error)) << error;
  EXPECT_EQ(records.size(), 1u);
  std::remove(path.c_str());

  EXPECT_FALSE(ReadFrameLog(kOut + "/no_such_frame_log_" + kTag, &records, &error));
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
}

// render-proc replays make-test-log's 5 s at 5x (about 1 s of frames) headless and exits at the
// end of the log; every frame must be in the log.
TEST(FrameLogTest, RenderProcWritesOneLinePerFrame) {
  const std::string log = kOut + "/frame_log_" + kTag + ".lcm";
  const std::string frames = kOut + "/frame_log_" + kTag + ".txt";
  const std::string err = kOut + "/frame_log_stderr_" + kTag + ".txt";
  ASSERT_EQ(std::system((std::string(MAKE_TEST_LOG_BIN) + " --out " + log + " 2>/dev/null").c_str()), 0);
  const int64_t before_us = rig::render::SteadyNowUs();
  const int status = std::system((std::string(RENDER_PROC_BIN) + " --headless --log " + log + " --speed 5 --width 160" +
                                  " --height 90 --no-hud --timeout-s 20 --frame-log " + frames + " 2>" + err)
                                     .c_str());
  const int64_t after_us = rig::render::SteadyNowUs();
  std::remove(log.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "render-proc failed, stderr in " << err;

  std::vector<FrameRecord> records;
  std::string error;
  ASSERT_TRUE(ReadFrameLog(frames, &records, &error)) << error;
  ASSERT_GE(records.size(), 10u);
  int64_t drawn = 0;
  for (size_t i = 0; i < records.size(); ++i) {
    const FrameRecord& r = records[i];
    // The same steady clock as this process, within the run.
    EXPECT_GE(r.start_us, before_us) << "frame " << i;
    EXPECT_GE(r.present_us, r.start_us) << "frame " << i;
    EXPECT_LE(r.present_us, after_us) << "frame " << i;
    if (i > 0) {
      EXPECT_GT(r.present_us, records[i - 1].present_us) << "frame " << i;
      EXPECT_GE(r.state_utime, records[i - 1].state_utime) << "frame " << i;
    }
    if (r.state_utime < 0) {
      EXPECT_EQ(r.render_utime, -1) << "frame " << i;
      continue;
    }
    ++drawn;
    EXPECT_LE(r.render_utime, r.state_utime) << "frame " << i;  // never past the newest state
    EXPECT_EQ(r.epoch, 0) << "frame " << i;
    EXPECT_GE(r.step, 0) << "frame " << i;
  }
  EXPECT_GE(drawn, 10);
  EXPECT_GE(records.back().state_utime, 4500000);  // the replay ran to (nearly) its end at 5 s
  // render-proc's own count at exit agrees with the lines.
  std::string text;
  if (FILE* f = std::fopen(err.c_str(), "r")) {
    char buffer[4096];
    size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) text.append(buffer, n);
    std::fclose(f);
  }
  EXPECT_NE(text.find(std::to_string(records.size()) + " frames, 0 write errors"), std::string::npos) << text;
  std::remove(frames.c_str());
  std::remove(err.c_str());
}

TEST(FrameLogTest, RefusedWithScreenshot) {
  const int status = std::system(
      (std::string(RENDER_PROC_BIN) + " --headless --log x.lcm --screenshot x.png --at 1 --frame-log x.txt 2>/dev/null")
          .c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 64);
}

}  // namespace
