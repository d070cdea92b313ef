#include <gtest/gtest.h>

#include <sstream>

#include "trot/experiments/ball_csv.hpp"

namespace trot::worldmodel {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseBallCsv(text, "in.csv");
  } catch (const BallCsvError& e) {
    return e.what();
  }
  return "";
}

TEST(BallCsv, ReadsSeenAndUnseenRows) {
  const auto rows = parseBallCsv("frame,x,y\n# comment\n0,800,1300\n1,,\n\n3, -12.5 ,1e3\r\n", "in.csv");
  ASSERT_EQ(rows.size(), 3U);
  EXPECT_EQ(rows[0].frame, 0);
  ASSERT_TRUE(rows[0].position.has_value());
  EXPECT_FLOAT_EQ(rows[0].position->x, 800.0F);
  EXPECT_FALSE(rows[1].position.has_value());
  EXPECT_EQ(rows[2].frame, 3);
  EXPECT_FLOAT_EQ(rows[2].position->x, -12.5F);
  EXPECT_FLOAT_EQ(rows[2].position->y, 1000.0F);
}

TEST(BallCsv, ErrorsNameTheLineAndField) {
  EXPECT_EQ(errorOf("frame,x,y\n0,1,2\n1,abc,2\n"), "in.csv:3: x: 'abc' is not a number (mm, or empty when not seen)");
  EXPECT_EQ(errorOf("0,1,2\n1,2\n"), "in.csv:2: expected 3 columns frame,x,y, found 2");
  EXPECT_EQ(errorOf("0,1,2,3\n"), "in.csv:1: expected 3 columns frame,x,y, found more");
  EXPECT_EQ(errorOf("0,1,2\n0,1,2\n"), "in.csv:2: frame: 0 does not follow frame 0 (frames must increase)");
  EXPECT_EQ(errorOf("0,,2\n"), "in.csv:1: x: empty while the other coordinate is given (both empty means not seen)");
  EXPECT_EQ(errorOf("0,1,nan\n"), "in.csv:1: y: nan is out of range (allowed -1e6..1e6 mm)");
  EXPECT_EQ(errorOf("0,1,1e9\n"), "in.csv:1: y: 1e9 is out of range (allowed -1e6..1e6 mm)");
  EXPECT_EQ(errorOf("-1,1,1\n"), "in.csv:1: frame: '-1' is not a frame number (allowed 0..1e9)");
  EXPECT_EQ(errorOf("frame,y,x\n"), "in.csv:1: header: expected 'frame,x,y'");
}

TEST(BallCsv, WritesEstimates) {
  std::ostringstream out;
  writeBallEstimateHeader(out);
  writeBallEstimate(out, 4, {{1.5F, 2.0F}, {-3.0F, 0.25F}, true});
  writeBallEstimate(out, 5, {});
  EXPECT_EQ(out.str(), "frame,x,y,vx,vy\n4,1.5,2,-3,0.25\n5,,,,\n");
}

}  // namespace
}  // namespace trot::worldmodel
