#pragma once
/// @file
/// The tar packs of the tar layout (layout.h), written and read with
/// libarchive.
///
/// Bytes: POSIX ustar, every member a regular file with mode 0644, uid and
/// gid 0, no user or group names, mtime 0 and no pax records, so a pack's
/// bytes depend only on its members. The writer is unblocked (each member's
/// header and data go to the file as they are appended, nothing is padded
/// to libarchive's 10 240-byte records) and a finished pack ends with the two
/// zero blocks of the end-of-archive marker and nothing after them. `tar`,
/// Python's `tarfile` and WebDataset-style loaders read the packs; a pack
/// still being written lacks the marker, which those readers accept too.
///
/// Crash safety: members are appended in id order and the generator commits
/// a sample's row only after its members are on disk, so after a kill the
/// packs hold the committed samples plus, possibly, a torn tail; the resume
/// cuts a pack back to its last committed member (ScanPack finds where the
/// complete members end) and appends from there.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

struct archive;

namespace agpush::pipeline {

struct PackMember {
  std::string name;
  std::string bytes;
};

/// Appends members to one pack file (a resource: the open archive).
class PackWriter {
 public:
  /// Opens `path` to write from byte `offset` on: 0 starts a new pack; a
  /// resumed pack continues after its last complete member. Whatever lies
  /// past `offset` is cut off first. Throws std::runtime_error naming the
  /// file.
  PackWriter(const std::filesystem::path& path, std::uint64_t offset);
  /// Without Finish() the pack is left without its end marker (a pack still
  /// being written), never with a marker in the middle.
  ~PackWriter();
  PackWriter(const PackWriter&) = delete;
  PackWriter& operator=(const PackWriter&) = delete;

  /// Writes the member's header and data; they are in the file when it
  /// returns (one base::NoteFileWrite per member). Throws std::runtime_error
  /// naming the pack and the member.
  void Append(const PackMember& member);
  /// Writes the end-of-archive marker and closes the file.
  void Finish();

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  archive* archive_ = nullptr;
  bool finished_ = false;
};

struct PackEntry {
  std::string name;
  std::uint64_t data = 0;  ///< byte offset of the member's data in the pack
  std::uint64_t size = 0;
  /// The offset just past the member's data padded to 512 bytes: where the
  /// next header starts.
  std::uint64_t end = 0;
};

struct PackScan {
  std::vector<PackEntry> entries;  ///< the complete members, in file order
  std::uint64_t complete_bytes = 0;  ///< where the last complete member ends
  bool finished = false;  ///< the end-of-archive marker follows the members
  bool torn = false;      ///< bytes after the complete members that are neither a member nor the marker
};

/// Reads a pack's member headers (libarchive) without reading their data.
/// A torn tail (a member cut off by a crash) is reported, not thrown.
/// Throws std::runtime_error naming the file when it is missing or holds
/// something that is not a plain ustar member (a corrupt header, a
/// compressed or pax archive, a member that is not a regular file).
PackScan ScanPack(const std::filesystem::path& path);

/// A member's bytes, read at its offset. Throws std::runtime_error naming
/// "PACK:MEMBER" when they cannot be read.
std::string ReadPackMember(const std::filesystem::path& path, const PackEntry& entry);

/// The members of a pack, with their bytes, in file order (a pack written
/// again, converted, or compared member by member).
std::vector<PackMember> ReadPackMembers(const std::filesystem::path& path);

}  // namespace agpush::pipeline
