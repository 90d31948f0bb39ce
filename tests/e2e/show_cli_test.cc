// `agpush show` end to end: exit codes, the PNG's size, default file names,
// and bad input that writes nothing.

#include "support/run_command.h"
#include "support/test_data.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace agpush {
namespace {

using test::RunCommand;

std::string Real() { return test::TestDataPath("real/dataset"); }

// Width and height from a PNG's IHDR chunk (bytes 16..23, big-endian).
std::pair<std::uint32_t, std::uint32_t> PngSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_GE(bytes.size(), 24u) << path;
  if (bytes.size() < 24) return {0, 0};
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

bool DirectoryIsEmpty(const std::string& dir) { return std::filesystem::is_empty(dir); }

// A real sample: a 640 × 480 depth panel beside the 480-px top-down panel,
// under a 64-row title band.
TEST(ShowCli, OneSampleToTheGivenFile) {
  const std::string out = test::MakeScratchDir() + "/milk.png";
  const auto r = RunCommand(test::AgpushExecutable() + " show " + Real() + " --id 1 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, out + "\n");
  EXPECT_EQ(PngSize(out), std::make_pair(640u + 480u, 64u + 480u));
}

TEST(ShowCli, DefaultNamesAreInTheCurrentDirectory) {
  const std::string dir = test::MakeScratchDir();
  auto r = RunCommand(test::AgpushExecutable() + " show " + Real() + " --id 3", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "show-00000003.png\n");
  EXPECT_TRUE(std::filesystem::is_regular_file(dir + "/show-00000003.png"));
  // The fixture's labels: topple, translate, rotate_left, rotate_right, so
  // four rows of 160 + 22 px under the 44-px title; 2 cells of 166 px each.
  r = RunCommand(test::AgpushExecutable() + " show " + Real() + " --sheet --per-label 2", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "sheet.png\n");
  EXPECT_EQ(PngSize(dir + "/sheet.png"), std::make_pair(150u + 2 * 166u + 6u, 44u + 4 * 182u + 6u));
}

TEST(ShowCli, UnknownIdIsAnErrorAndWritesNothing) {
  const std::string dir = test::MakeScratchDir();
  const auto r = RunCommand(test::AgpushExecutable() + " show " + Real() + " --id 99", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "agpush: error: " + Real() + ": no sample with id 99 (its ids run from 0 to 11)\n");
  EXPECT_TRUE(DirectoryIsEmpty(dir));
}

TEST(ShowCli, NotADatasetIsAnErrorAndWritesNothing) {
  const std::string dir = test::MakeScratchDir();
  const auto r = RunCommand(test::AgpushExecutable() + " show " + dir + " --sheet", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "agpush: error: " + dir + ": not an agpush dataset (no samples.csv)\n");
  EXPECT_TRUE(DirectoryIsEmpty(dir));
}

TEST(ShowCli, PerLabelBelowOneIsAnErrorNamingTheFlag) {
  const std::string dir = test::MakeScratchDir();
  const auto r = RunCommand(test::AgpushExecutable() + " show " + Real() + " --sheet --per-label 0", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "agpush: error: show: --per-label: '0' is out of range [1, 200]\n");
  EXPECT_TRUE(DirectoryIsEmpty(dir));
}

TEST(ShowCli, ExactlyOneOfIdAndSheet) {
  const std::string dir = test::MakeScratchDir();
  auto r = RunCommand(test::AgpushExecutable() + " show " + Real(), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "agpush: error: show: give exactly one of --id N and --sheet\n");
  r = RunCommand(test::AgpushExecutable() + " show " + Real() + " --id 1 --sheet", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(DirectoryIsEmpty(dir));
}

// The extension of --out chooses a picture or a 3-D view; any other is
// named, before anything is read or written.
TEST(ShowCli, UnknownOutputExtensionIsAnErrorNamingIt) {
  const std::string dir = test::MakeScratchDir();
  auto r = RunCommand(test::AgpushExecutable() + " show " + Real() + " --id 1 --out x.jpg", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "agpush: error: show: --out x.jpg: unknown extension '.jpg' (.png draws a picture, .html a 3-D view)\n");
  r = RunCommand(test::AgpushExecutable() + " show " + Real() + " --sheet --out sheet", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "agpush: error: show: --out sheet: no extension (.png draws a picture, .html a 3-D view)\n");
  EXPECT_TRUE(DirectoryIsEmpty(dir));
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t Count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// A real sample has no poses: its page says so under the title, as the PNG does.
TEST(ShowCli, OneSampleAndASheetAs3dViews) {
  const std::string dir = test::MakeScratchDir();
  auto r = RunCommand(test::AgpushExecutable() + " show " + Real() + " --id 1 --out milk.html", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "milk.html\n");
  std::string html = ReadText(dir + "/milk.html");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>\n", 0), 0u);
  EXPECT_NE(html.find("<h1 id=\"title\">00000001  milk upright  push top  label topple</h1>"), std::string::npos);
  EXPECT_NE(html.find("<p id=\"subtitle\">not in the dataset: object poses, contact point</p>"), std::string::npos);
  r = RunCommand(test::AgpushExecutable() + " show " + Real() + " --sheet --per-label 2 --out sheet.html", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  html = ReadText(dir + "/sheet.html");
  EXPECT_EQ(Count(html, "<div class=\"sheet-row\">"), 4u);  // topple, translate, rotate_left, rotate_right
  EXPECT_EQ(Count(html, "<div class=\"cell-view\""), 8u);
  EXPECT_EQ(Count(html, "<canvas"), 1u);  // one WebGL canvas for every cell
}

}  // namespace
}  // namespace agpush
