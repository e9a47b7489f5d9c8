// End to end: make-test-log writes a replay, render-proc --headless renders screenshots from
// it, and the pixels must show the orange vessel standing (t = 4.5 s) or lying (t = 1.0 s).
#include <gtest/gtest.h>

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include <algorithm>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace {

#include <unistd.h>

// The log and stderr capture per process: ctest -j runs each test in its own process, all
// sharing this folder. Screenshot names differ between tests and are kept for inspection.
const std::string kOut = RENDER_TEST_OUT_DIR;
const std::string kTag = std::to_string(getpid());
const std::string kLog = kOut + "/e2e_test_" + kTag + ".lcm";
const std::string kStderr = kOut + "/stderr_" + kTag + ".txt";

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

std::string Screenshot(const std::string& name, double at_s, const std::string& camera) {
  return std::string(RENDER_PROC_BIN) + " --headless --log " + kLog + " --screenshot " + kOut + "/" + name + " --at " +
         std::to_string(at_s) + " --camera " + camera +
         " --orbit-yaw-deg -120 --orbit-pitch-deg 20 --width 640 --height 360";
}

struct Region {
  int count = 0;
  int min_x = 1 << 30, min_y = 1 << 30, max_x = -1, max_y = -1;
  int width() const { return max_x - min_x + 1; }
  int height() const { return max_y - min_y + 1; }
};

// Orange: red dominant, green between ~0.25 and ~0.65 of red, little blue. Nothing else on site
// is drawn in that hue (render/palette.h).
Region FindOrange(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* pixels = stbi_load(path.c_str(), &w, &h, &channels, 3);
  Region region;
  if (!pixels) {
    ADD_FAILURE() << "cannot read " << path;
    return region;
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const unsigned char* p = pixels + 3 * (y * w + x);
      const float r = p[0], g = p[1], b = p[2];
      if (r > 100 && g > 0.25f * r && g < 0.65f * r && b < 0.25f * r) {
        ++region.count;
        region.min_x = std::min(region.min_x, x);
        region.max_x = std::max(region.max_x, x);
        region.min_y = std::min(region.min_y, y);
        region.max_y = std::max(region.max_y, y);
      }
    }
  }
  stbi_image_free(pixels);
  return region;
}

class ScreenshotTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_EQ(RunCommand(std::string(MAKE_TEST_LOG_BIN) + " --out " + kLog), 0) << LastStderr();
  }
  static void TearDownTestSuite() {
    std::remove(kLog.c_str());
    std::remove(kStderr.c_str());
  }
};

TEST_F(ScreenshotTest, VesselStandsVerticalAtFourAndAHalfSeconds) {
  ASSERT_EQ(RunCommand(Screenshot("vertical.png", 4.5, "orbit")), 0) << LastStderr();
  const Region orange = FindOrange(kOut + "/vertical.png");
  ASSERT_GT(orange.count, 200) << "no vessel in the picture";
  EXPECT_GT(orange.height(), orange.width() * 2) << orange.width() << " x " << orange.height();
}

TEST_F(ScreenshotTest, VesselLiesHorizontalAtOneSecond) {
  ASSERT_EQ(RunCommand(Screenshot("horizontal.png", 1.0, "orbit")), 0) << LastStderr();
  const Region orange = FindOrange(kOut + "/horizontal.png");
  ASSERT_GT(orange.count, 200) << "no vessel in the picture";
  EXPECT_GT(orange.width(), orange.height() * 2) << orange.width() << " x " << orange.height();
}

TEST_F(ScreenshotTest, EveryCameraRendersTheSite) {
  for (const char* camera : {"cab-main", "cab-tail", "hook-main", "hook-tail", "free"}) {
    const std::string name = std::string("camera_") + camera + ".png";
    ASSERT_EQ(RunCommand(Screenshot(name, 2.5, camera)), 0) << camera << ": " << LastStderr();
    int w = 0, h = 0, c = 0;
    unsigned char* pixels = stbi_load((kOut + "/" + name).c_str(), &w, &h, &c, 3);
    ASSERT_NE(pixels, nullptr) << name;
    EXPECT_EQ(w, 640);
    EXPECT_EQ(h, 360);
    stbi_image_free(pixels);
  }
}

TEST_F(ScreenshotTest, ATimeBeyondTheLogFailsWithAClearMessage) {
  EXPECT_NE(RunCommand(Screenshot("never.png", 99.0, "orbit")), 0);
  EXPECT_NE(LastStderr().find("never reached"), std::string::npos) << LastStderr();
}

TEST_F(ScreenshotTest, BadFlagsFailWithTheFlagNamed) {
  EXPECT_NE(RunCommand(std::string(RENDER_PROC_BIN) + " --headless --camera sideways"), 0);
  EXPECT_NE(LastStderr().find("--camera sideways"), std::string::npos) << LastStderr();
  EXPECT_NE(RunCommand(std::string(RENDER_PROC_BIN) + " --headless --screenshot x.png"), 0);
  EXPECT_NE(LastStderr().find("--at"), std::string::npos) << LastStderr();
}

// Far steel is drawn as one lit, wide line per member (render/renderer.h line_below_px); it
// must look like the boxes and I-beams it stands for. The reference is the same view with
// --line-below-px 0 (no lines: I-beams near, boxes far). On the shipped 2682-member frame, from
// views that see it at 40-250 m, from above and from low down: at most 3 % of the pixels may
// differ by more than 24 levels in a channel, and the mean brightness by 1.5 levels of 255.
// (It fails where it should: with every line one pixel wide the low orbit view differed in 9 %
// of its pixels, with each line lit as its depth face whatever the view in 7-14 % of each view.)
struct ImageDifference {
  double differing_fraction = 1.0;  // pixels with a channel more than 24 levels off
  double mean_level_difference = 255.0;  // test image minus reference, mean over all channels
};

ImageDifference Compare(const std::string& reference_path, const std::string& test_path) {
  int w = 0, h = 0, c = 0, w2 = 0, h2 = 0;
  unsigned char* a = stbi_load(reference_path.c_str(), &w, &h, &c, 3);
  unsigned char* b = stbi_load(test_path.c_str(), &w2, &h2, &c, 3);
  ImageDifference result;
  if (a != nullptr && b != nullptr && w == w2 && h == h2) {
    int64_t differing = 0, level_sum = 0;
    for (int i = 0; i < w * h; ++i) {
      int worst = 0;
      for (int k = 0; k < 3; ++k) {
        const int d = static_cast<int>(b[3 * i + k]) - static_cast<int>(a[3 * i + k]);
        worst = std::max(worst, std::abs(d));
        level_sum += d;
      }
      differing += worst > 24 ? 1 : 0;
    }
    result.differing_fraction = static_cast<double>(differing) / (w * h);
    result.mean_level_difference = static_cast<double>(level_sum) / (3.0 * w * h);
  } else {
    ADD_FAILURE() << "cannot read " << reference_path << " and " << test_path << " at one size";
  }
  stbi_image_free(a);
  stbi_image_free(b);
  return result;
}

TEST(SteelLinesScreenshotTest, FarSteelAsLitLinesLooksLikeItsBoxesWithin3PercentOfPixels) {
  const std::string log = kOut + "/steel_lines_" + kTag + ".lcm";
  ASSERT_EQ(RunCommand(std::string(MAKE_TEST_LOG_BIN) + " --out " + log + " --scene-file " + RIG_SOURCE_DIR +
                       "/configs/scenes/frame_2682.yaml --duration-s 1"),
            0)
      << LastStderr();
  struct View {
    const char* name;
    const char* flags;
  };
  const View views[] = {{"orbit_high", "--camera orbit --orbit-yaw-deg -120 --orbit-pitch-deg 35"},
                        {"orbit_low", "--camera orbit --orbit-yaw-deg 60 --orbit-pitch-deg 4"},
                        {"setdown", "--camera setdown"}};
  for (const View& view : views) {
    const std::string base = std::string(RENDER_PROC_BIN) + " --headless --no-hud --width 640 --height 540 --log " +
                             log + " --at 0.5 " + view.flags + " --screenshot " + kOut + "/steel_" + view.name;
    ASSERT_EQ(RunCommand(base + "_boxes.png --line-below-px 0"), 0) << view.name << ": " << LastStderr();
    ASSERT_EQ(RunCommand(base + "_lines.png"), 0) << view.name << ": " << LastStderr();
    const std::string stem = kOut + "/steel_" + view.name;
    const ImageDifference d = Compare(stem + "_boxes.png", stem + "_lines.png");
    EXPECT_LT(d.differing_fraction, 0.03) << view.name;
    EXPECT_LT(std::abs(d.mean_level_difference), 1.5) << view.name;
    std::printf("%s: %.2f %% of the pixels differ, mean %+.2f levels\n", view.name, 100.0 * d.differing_fraction,
                d.mean_level_difference);
  }
  std::remove(log.c_str());
}

}  // namespace
