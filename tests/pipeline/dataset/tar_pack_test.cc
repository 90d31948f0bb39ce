#include "agpush/pipeline/dataset/tar_pack.h"

#include "agpush/base/files.h"
#include "support/expect_throws_message.h"
#include "support/run_command.h"
#include "support/test_data.h"

#include <archive.h>
#include <archive_entry.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace agpush::pipeline {
namespace {

namespace fs = std::filesystem;

std::vector<PackMember> Members() {
  return {{"00000000.cloud.pcd", std::string(700, 'c')},
          {"00000000.trajectory.csv", "t,x,y,z\n0,1,2,3\n"},
          {"00000001.poses.csv", ""},
          {"00000001.trajectory.csv", std::string(512, 't')}};
}

std::string Write(const fs::path& path, const std::vector<PackMember>& members, bool finish) {
  {
    PackWriter w(path, 0);
    for (const auto& m : members) w.Append(m);
    if (finish) w.Finish();
  }
  return base::ReadTextFile(path.string(), "pack");
}

// Octal header fields, by the ustar layout (POSIX.1-1988): name 0..99,
// mode 100, uid 108, gid 116, size 124, mtime 136, typeflag 156, magic 257.
std::string Field(const std::string& block, std::size_t at, std::size_t n) {
  const std::string f = block.substr(at, n);
  return f.substr(0, f.find('\0'));
}

TEST(TarPack, UstarHeadersHoldOnlyNameSizeAndFixedFields) {
  const std::string bytes = Write(test::MakeScratchDir() + "/p.tar", Members(), true);
  // 700 bytes pad to 1024, 16 to 512, 0 to 0, 512 to 512; four headers; the marker.
  ASSERT_EQ(bytes.size(), 4 * 512u + 1024 + 512 + 0 + 512 + 1024);
  const std::string h = bytes.substr(0, 512);
  EXPECT_EQ(Field(h, 0, 100), "00000000.cloud.pcd");
  EXPECT_EQ(Field(h, 100, 8), "000644 ");
  EXPECT_EQ(Field(h, 108, 8), "000000 ");
  EXPECT_EQ(Field(h, 116, 8), "000000 ");
  EXPECT_EQ(Field(h, 124, 12), "00000001274 ");  // 700 in octal
  EXPECT_EQ(Field(h, 136, 12), "00000000000 ");  // mtime 0
  EXPECT_EQ(h[156], '0');                        // a regular file
  EXPECT_EQ(h.substr(257, 8), std::string("ustar\0" "00", 8));
  EXPECT_EQ(Field(h, 265, 32), "");              // no user name
  EXPECT_EQ(bytes.substr(bytes.size() - 1024), std::string(1024, '\0'));
  // The data follows its header unchanged.
  EXPECT_EQ(bytes.substr(512, 700), std::string(700, 'c'));
}

TEST(TarPack, ScanFindsEveryMemberAndReadsItsBytes) {
  const fs::path path = test::MakeScratchDir() + "/p.tar";
  Write(path, Members(), true);
  const PackScan scan = ScanPack(path);
  ASSERT_EQ(scan.entries.size(), 4u);
  EXPECT_TRUE(scan.finished);
  EXPECT_FALSE(scan.torn);
  EXPECT_EQ(scan.entries[1].name, "00000000.trajectory.csv");
  EXPECT_EQ(scan.entries[1].data, 512u + 1024 + 512);
  EXPECT_EQ(scan.complete_bytes, fs::file_size(path) - 1024);
  const std::vector<PackMember> back = ReadPackMembers(path);
  ASSERT_EQ(back.size(), 4u);
  for (std::size_t k = 0; k < back.size(); ++k) {
    EXPECT_EQ(back[k].name, Members()[k].name);
    EXPECT_EQ(back[k].bytes, Members()[k].bytes);
  }
  // GNU tar lists what agpush wrote.
  const auto r = test::RunCommand("tar -tf " + path.string());
  EXPECT_EQ(r.out, "00000000.cloud.pcd\n00000000.trajectory.csv\n00000001.poses.csv\n00000001.trajectory.csv\n");
}

// A pack written in two runs (the second continuing after the first's last
// member) has the bytes of one written in one go.
TEST(TarPack, AResumedPackEqualsOneWrittenInOneRun) {
  const std::string dir = test::MakeScratchDir();
  const auto members = Members();
  const std::string whole = Write(dir + "/whole.tar", members, true);
  const fs::path part = dir + "/part.tar";
  Write(part, {members[0], members[1]}, false);
  const PackScan first = ScanPack(part);
  EXPECT_FALSE(first.finished);
  EXPECT_FALSE(first.torn);
  {
    PackWriter w(part, first.complete_bytes);
    w.Append(members[2]);
    w.Append(members[3]);
    w.Finish();
  }
  EXPECT_EQ(base::ReadTextFile(part.string(), "pack"), whole);
}

// Every cut of a pack (what a crash leaves) scans as its complete members
// and a torn tail, never as an error.
TEST(TarPack, EveryCutScansAsItsCompleteMembers) {
  const std::string dir = test::MakeScratchDir();
  const std::string whole = Write(dir + "/whole.tar", Members(), true);
  const std::vector<std::uint64_t> ends = {512 + 1024, 512 + 1024 + 1024, 512 + 1024 + 1024 + 512,
                                           512 + 1024 + 1024 + 512 + 1024};
  for (std::size_t cut = 0; cut <= whole.size(); cut += 61) {
    const std::string path = dir + "/cut.tar";
    base::WriteFileAtomically(path, whole.substr(0, cut));
    const PackScan scan = ScanPack(path);
    std::size_t complete = 0;
    while (complete < ends.size() && ends[complete] <= cut) ++complete;
    EXPECT_EQ(scan.entries.size(), complete) << "cut at " << cut;
    EXPECT_EQ(scan.complete_bytes, complete ? ends[complete - 1] : 0) << "cut at " << cut;
    EXPECT_EQ(scan.torn, cut != scan.complete_bytes) << "cut at " << cut;
    EXPECT_FALSE(scan.finished) << "cut at " << cut;
  }
}

TEST(TarPack, CorruptAndForeignPacksNameTheFile) {
  const std::string dir = test::MakeScratchDir();
  std::string bytes = Write(dir + "/p.tar", Members(), true);
  bytes[512 + 1024 + 3] ^= 0x5a;  // the second header's name: its checksum no longer matches
  base::WriteFileAtomically(dir + "/corrupt.tar", bytes);
  EXPECT_THROW_MESSAGE(ScanPack(dir + "/corrupt.tar"), std::runtime_error,
                       ::testing::StartsWith(dir + "/corrupt.tar: corrupt tar header at byte 1536"));
  EXPECT_THROW_MESSAGE(ScanPack(dir + "/none.tar"), std::runtime_error, ::testing::StrEq(dir + "/none.tar: missing pack"));
  // A pax archive (what GNU tar or Python write by default for long names)
  // has extension headers before the member: not a pack agpush wrote.
  {
    archive* a = archive_write_new();
    archive_write_set_format_pax(a);
    ASSERT_EQ(archive_write_open_filename(a, (dir + "/pax.tar").c_str()), ARCHIVE_OK);
    archive_entry* e = archive_entry_new();
    archive_entry_set_pathname(e, (std::string(120, 'n') + ".cloud.pcd").c_str());
    archive_entry_set_filetype(e, AE_IFREG);
    archive_entry_set_size(e, 3);
    archive_write_header(a, e);
    archive_write_data(a, "abc", 3);
    archive_entry_free(e);
    archive_write_free(a);
  }
  EXPECT_THROW_MESSAGE(ScanPack(dir + "/pax.tar"), std::runtime_error,
                       ::testing::HasSubstr("is not a plain ustar file as agpush writes them"));
}

}  // namespace
}  // namespace agpush::pipeline
