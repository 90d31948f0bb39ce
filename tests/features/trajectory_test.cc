#include "agpush/features/trajectory.h"

#include "support/test_data.h"

#include <gtest/gtest.h>

#include <cmath>

namespace agpush::features {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseTrajectoryCsv(text, "push.csv");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Trajectory, LoadsTheMilkPush) {
  const Trajectory t = LoadTrajectoryCsv(test::SharedDataPath("kinect/milk_push.csv"));
  ASSERT_EQ(t.size(), 61u);
  EXPECT_DOUBLE_EQ(t[0].t, 0.0);
  EXPECT_DOUBLE_EQ(t[0].p_WF.x(), -0.056526);
  EXPECT_DOUBLE_EQ(t[0].p_WF.y(), 0.597433);
  EXPECT_DOUBLE_EQ(t[0].p_WF.z(), 0.127485);
  EXPECT_DOUBLE_EQ(t[60].t, 1.0);
  EXPECT_DOUBLE_EQ(t[60].p_WF.y(), 0.747433);
}

TEST(Trajectory, FormatRoundTripsExactly) {
  // Values of at most 9 significant digits come back as the same doubles.
  // (This used to round them through float first, which %.9g does not
  // round-trip as a double: 1e-7f prints 1.00000001e-07. GCC 12 at -O2
  // folded Eigen's cast<float>().cast<double>() away, so it passed there and
  // failed under clang; the ASan tree found it.)
  const Trajectory t = {{0.0, {0.1, -0.2, 0.3}}, {0.016666667, {0.125, 1e-7, 2.5}}};
  const std::string text = FormatTrajectoryCsv(t);
  EXPECT_EQ(text.substr(0, 8), "t,x,y,z\n");
  const Trajectory back = ParseTrajectoryCsv(text, "mem");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].p_WF, t[1].p_WF);
  EXPECT_EQ(FormatTrajectoryCsv(back), text);
}

TEST(Trajectory, ValidateNamesTheSample) {
  auto error = [](const Trajectory& t) {
    try {
      ValidateTrajectory(t, "trajectory");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error({{0.0, {0, 0, 0}}, {0.1, {0, 0.01, 0}}}), "");
  EXPECT_EQ(error({{0.0, {0, 0, 0}}}), "trajectory: the trajectory has 1 sample(s); a push needs at least 2");
  EXPECT_EQ(error({{0.0, {0, 0, 0}}, {0.1, {0, NAN, 0}}}), "trajectory: sample 1 is not finite");
  EXPECT_EQ(error({{0.2, {0, 0, 0}}, {0.1, {0, 0, 0}}}), "trajectory: sample 1: time goes backwards (0.1 after 0.2)");
}

TEST(Trajectory, AcceptsCrLfLineEnds) {
  const Trajectory t = ParseTrajectoryCsv("t,x,y,z\r\n0,1,2,3\r\n0.5,1,2.5,3\r\n", "crlf.csv");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].p_WF, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(t[1].t, 0.5);
}

TEST(Trajectory, BadInputNamesFileAndLine) {
  EXPECT_EQ(ErrorOf(""), "push.csv: empty trajectory file, expected header t,x,y,z");
  EXPECT_EQ(ErrorOf("time,x,y,z\n0,0,0,0\n"), "push.csv:1: trajectory header must be 't,x,y,z', got 'time,x,y,z'");
  EXPECT_EQ(ErrorOf("t,x,y,z\n0,0,0\n"), "push.csv:2: expected 4 fields t,x,y,z, got 3");
  EXPECT_EQ(ErrorOf("t,x,y,z\n0,0,0,0\n0.1,0,zz,0\n"), "push.csv:3: y: 'zz' is not a finite number");
  EXPECT_EQ(ErrorOf("t,x,y,z\n0.5,0,0,0\n0.25,0,0,0\n"), "push.csv:3: time goes backwards (0.25 after 0.5)");
  EXPECT_EQ(ErrorOf("t,x,y,z\n"), "push.csv: the trajectory has 0 sample(s); a push needs at least 2");
  EXPECT_EQ(ErrorOf("t,x,y,z\n0,0.1,0.2,0.03\n"), "push.csv: the trajectory has 1 sample(s); a push needs at least 2");
}

TEST(Trajectory, MissingFileIsARuntimeError) {
  EXPECT_THROW(LoadTrajectoryCsv("/nonexistent/push.csv"), std::runtime_error);
}

}  // namespace
}  // namespace agpush::features
