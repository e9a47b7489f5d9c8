// End to end: render-proc --headless draws the HUD into the framebuffer that screenshots read
// back. The same frame of a make-test-log replay with and without --no-hud differs in the
// top-left panel and nowhere far from it; a paused log (--run-state 1) adds the centred banner.
// The PNGs stay in the build folder (hud_*.png) for a look.
#include <gtest/gtest.h>
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

const std::string kOut = RENDER_TEST_OUT_DIR;
const std::string kTag = std::to_string(getpid());
const std::string kRunningLog = kOut + "/hud_running_" + kTag + ".lcm";
const std::string kPausedLog = kOut + "/hud_paused_" + kTag + ".lcm";
const std::string kStderr = kOut + "/hud_stderr_" + kTag + ".txt";
constexpr int kWidth = 960, kHeight = 540;  // the launcher's live screenshot size
constexpr double kAt_s = 2.5;               // the test log's collision alarms are active

int RunCommand(const std::string& command) {
  const int status = std::system((command + " 2>" + kStderr).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string LastStderr() {
  std::string text;
  if (FILE* f = std::fopen(kStderr.c_str(), "r")) {
    char buffer[4096];
    size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof(buffer), f)) > 0) text.append(buffer, n);
    std::fclose(f);
  }
  return text;
}

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

// Renders the cab-main view of `log` at kAt_s into build/.../NAME and reads it back.
Image Shot(const std::string& log, const std::string& name, const std::string& extra) {
  const std::string path = kOut + "/" + name;
  const std::string command = std::string(RENDER_PROC_BIN) + " --headless --log " + log + " --screenshot " + path +
                              " --at " + std::to_string(kAt_s) + " --camera cab-main --station station-a --width " +
                              std::to_string(kWidth) + " --height " + std::to_string(kHeight) + " " + extra;
  Image image;
  const int rc = RunCommand(command);
  EXPECT_EQ(rc, 0) << command << "\n" << LastStderr();
  int channels = 0;
  unsigned char* pixels = stbi_load(path.c_str(), &image.width, &image.height, &channels, 3);
  if (!pixels) {
    ADD_FAILURE() << "cannot read " << path;
    return image;
  }
  image.rgb.assign(pixels, pixels + 3 * image.width * image.height);
  stbi_image_free(pixels);
  return image;
}

// Pixels of [x0, x1) x [y0, y1) (top row 0) that differ by more than 8 in any channel.
int Differing(const Image& a, const Image& b, int x0, int y0, int x1, int y1) {
  if (a.width != b.width || a.height != b.height || a.rgb.empty()) {
    ADD_FAILURE() << "images of different sizes";
    return -1;
  }
  int count = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const size_t i = 3 * (static_cast<size_t>(y) * a.width + x);
      for (int c = 0; c < 3; ++c) {
        if (std::abs(a.rgb[i + c] - b.rgb[i + c]) > 8) {
          ++count;
          break;
        }
      }
    }
  }
  return count;
}

// The load's hue as screenshot_test.cc and tests/integration/png_vessel.py find the vessel.
bool IsOrange(const unsigned char* p) {
  const float r = p[0], g = p[1], b = p[2];
  return r > 100 && g > 0.25f * r && g < 0.65f * r && b < 0.25f * r;
}

// Pixels that read as the vessel's orange in `with` but not in `without`: the HUD must add none,
// or the launcher's vessel checks would see a wider vessel.
int OrangeAdded(const Image& with, const Image& without) {
  int count = 0;
  for (size_t i = 0; i + 2 < with.rgb.size() && i + 2 < without.rgb.size(); i += 3) {
    count += IsOrange(&with.rgb[i]) && !IsOrange(&without.rgb[i]);
  }
  return count;
}

class HudScreenshotTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string make = std::string(MAKE_TEST_LOG_BIN) + " --clearances";
    ASSERT_EQ(RunCommand(make + " --out " + kRunningLog), 0) << LastStderr();
    ASSERT_EQ(RunCommand(make + " --run-state 1 --out " + kPausedLog), 0) << LastStderr();
  }
  static void TearDownTestSuite() {
    std::remove(kRunningLog.c_str());
    std::remove(kPausedLog.c_str());
    std::remove(kStderr.c_str());
  }
};

// The panel: top-left, a few hundred pixels wide; the banner: centred.
constexpr int kPanelX1 = 360, kPanelY1 = 150;
constexpr int kCentreX0 = kWidth / 2 - 150, kCentreX1 = kWidth / 2 + 150;
constexpr int kCentreY0 = kHeight / 2 - 20, kCentreY1 = kHeight / 2 + 20;

TEST_F(HudScreenshotTest, HudPanelIsInTheScreenshotAndNoHudLeavesTheSceneAlone) {
  const Image with = Shot(kRunningLog, "hud_running.png", "");
  const Image without = Shot(kRunningLog, "hud_running_no_hud.png", "--no-hud");
  ASSERT_EQ(with.width, kWidth);
  // Eight lines of text on a darkened panel: thousands of pixels change.
  EXPECT_GT(Differing(with, without, 0, 0, kPanelX1, kPanelY1), 3000);
  // Far from the panel (right half, lower half) nothing changes; running: no banner.
  EXPECT_EQ(Differing(with, without, kWidth / 2, kHeight / 2, kWidth, kHeight), 0);
  EXPECT_EQ(Differing(with, without, kCentreX0, kCentreY0, kCentreX1, kCentreY1), 0);
  EXPECT_EQ(OrangeAdded(with, without), 0);
}

TEST_F(HudScreenshotTest, PausedWorldStateShowsTheBannerInTheCentre) {
  const Image paused = Shot(kPausedLog, "hud_paused.png", "");
  const Image paused_no_hud = Shot(kPausedLog, "hud_paused_no_hud.png", "--no-hud");
  EXPECT_GT(Differing(paused, paused_no_hud, kCentreX0, kCentreY0, kCentreX1, kCentreY1), 2000);
  // The bottom strip stays clear of panel and banner.
  EXPECT_EQ(Differing(paused, paused_no_hud, 0, kHeight - 60, kWidth, kHeight), 0);
  EXPECT_EQ(OrangeAdded(paused, paused_no_hud), 0);
}

TEST_F(HudScreenshotTest, BadHudFlagsFailWithTheFlagNamed) {
  EXPECT_NE(RunCommand(std::string(RENDER_PROC_BIN) + " --headless --log " + kRunningLog + " --station"), 0);
  EXPECT_NE(LastStderr().find("--station needs a value"), std::string::npos) << LastStderr();
}

}  // namespace
