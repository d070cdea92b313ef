// The labelling tool end to end: `trot colortable label --script` with its OpenCV window open
// under Xvfb (and once headless), then the masks it wrote are read back and checked pixel by
// pixel: a point, a dragged rectangle, a region click on a pre-segmented image, erasing, and
// moving to the next image.
//
//   trot_test_label_tool TROT [XVFB_RUN]
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

namespace {
std::string gTrot;
std::string gXvfbRun;

namespace fs = std::filesystem;

struct Folder {
  fs::path dir;
  Folder() {
    dir = fs::temp_directory_path() /
          ("trot_label_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Folder() { fs::remove_all(dir); }
};

// Two YUV images (written as --yuv-png): a left half of one colour and a right half of another
// with a little deterministic texture, so the region merger has two clear regions.
void writeImages(const fs::path& dir) {
  for (int n = 0; n < 2; ++n) {
    cv::Mat yuv(40, 60, CV_8UC3);
    for (int y = 0; y < yuv.rows; ++y)
      for (int x = 0; x < yuv.cols; ++x) {
        const int wiggle = (x * 7 + y * 3) % 5 - 2;
        yuv.at<cv::Vec3b>(y, x) = x < 30 ? cv::Vec3b(static_cast<std::uint8_t>(90 + wiggle), 90, 80)
                                         : cv::Vec3b(static_cast<std::uint8_t>(150 + wiggle), 60, 200);
      }
    ASSERT_TRUE(cv::imwrite((dir / ("img" + std::to_string(n) + ".png")).string(), yuv));
  }
}

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void labelAndCheck(bool window) {
  Folder f;
  writeImages(f.dir);
  {
    std::ofstream script(f.dir / "script.txt");
    script << "# scripted session\n"
              "color orange\n"
              "point 3 4\n"
              "color green\n"
              "drag 10 20 14 22\n"  // 5 x 3 pixels
              "color 0\n"
              "point 12 21\n"  // erase one of them
              "color white\n"
              "region 45 10\n"  // the whole right half
              "next\n"          // saves img0 and opens img1
              "color pink\n"
              "drag 0 0 1 1\n"
              "color background\n"
              "brush 20 20 1\n"  // a plus of 5 pixels
              "drag 40 5 49 14\n"
              "undo\n"  // takes the drag back, keeps the brush
              "save\n"
              "quit\n";
  }
  const std::string tool = gTrot + " colortable label --yuv-png --images " + f.dir.string() + " --script " +
                           (f.dir / "script.txt").string() + (window ? "" : " --no-window") + " > " +
                           (f.dir / "out.txt").string() + " 2>&1";
  const std::string command = window ? gXvfbRun + " -a -s '-screen 0 640x480x24' " + tool : tool;
  ASSERT_EQ(run(command), 0) << command << "\n" << std::ifstream(f.dir / "out.txt").rdbuf();

  const cv::Mat a = cv::imread((f.dir / "img0.labels.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(a.empty());
  ASSERT_EQ(a.type(), CV_8UC1);
  ASSERT_EQ(a.size(), cv::Size(60, 40));
  EXPECT_EQ(a.at<std::uint8_t>(4, 3), 5);  // orange
  int green = 0, white = 0, other = 0;
  for (int y = 0; y < a.rows; ++y)
    for (int x = 0; x < a.cols; ++x) {
      const int v = a.at<std::uint8_t>(y, x);
      if (v == 2) {
        ++green;
        EXPECT_TRUE(x >= 10 && x <= 14 && y >= 20 && y <= 22) << x << "," << y;
      } else if (v == 1) {
        ++white;
        EXPECT_GE(x, 30) << "the region is the right half only";
      } else if (v != 0 && !(x == 3 && y == 4)) {
        ++other;
      }
    }
  EXPECT_EQ(green, 14);  // 15 dragged, one erased
  EXPECT_EQ(a.at<std::uint8_t>(21, 12), 0);
  EXPECT_EQ(white, 30 * 40);  // region click: the right half, every pixel
  EXPECT_EQ(other, 0);

  const cv::Mat b = cv::imread((f.dir / "img1.labels.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(b.empty());
  EXPECT_EQ(cv::countNonZero(b), 4 + 5);
  EXPECT_EQ(b.at<std::uint8_t>(1, 1), 8);  // pink
  for (const cv::Point p :
       {cv::Point(20, 20), cv::Point(19, 20), cv::Point(21, 20), cv::Point(20, 19), cv::Point(20, 21)})
    EXPECT_EQ(b.at<std::uint8_t>(p), 10) << p;  // background
  EXPECT_EQ(b.at<std::uint8_t>(10, 45), 0);     // the undone drag

  // The tool reports what it saved, one JSON line per save.
  std::ifstream out(f.dir / "out.txt");
  const std::string text((std::istreambuf_iterator<char>(out)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("img0.labels.png\", \"labelled_pixels\": 1215"), std::string::npos) << text;
  EXPECT_NE(text.find("img1.labels.png\", \"labelled_pixels\": 9"), std::string::npos) << text;
}

TEST(LabelTool, ScriptedSessionWithTheWindowUnderXvfb) {
  if (gXvfbRun.empty() || !fs::exists(gXvfbRun)) FAIL() << "xvfb-run not found: run toolchain/install-deps.sh";
  labelAndCheck(true);
}

TEST(LabelTool, ScriptedSessionHeadless) { labelAndCheck(false); }

TEST(LabelTool, BadScriptLineNamesTheLine) {
  Folder f;
  writeImages(f.dir);
  { std::ofstream(f.dir / "bad.txt") << "color orange\npoint 3\n"; }
  const std::string command = gTrot + " colortable label --no-window --yuv-png --images " + f.dir.string() +
                              " --script " + (f.dir / "bad.txt").string() + " > " + (f.dir / "out.txt").string() +
                              " 2>&1";
  EXPECT_EQ(run(command), 2);
  std::ifstream out(f.dir / "out.txt");
  const std::string text((std::istreambuf_iterator<char>(out)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("bad.txt:2"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(f.dir / "img0.labels.png"));
}
}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s TROT [XVFB_RUN]\n", argv[0]);
    return 2;
  }
  gTrot = argv[1];
  if (argc > 2) gXvfbRun = argv[2];
  return RUN_ALL_TESTS();
}
