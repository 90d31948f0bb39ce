#include "agpush/pipeline/dataset/tar_pack.h"

#include "agpush/base/files.h"

#include <archive.h>
#include <archive_entry.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t kBlock = 512;

std::uint64_t Padded(std::uint64_t n) { return (n + kBlock - 1) / kBlock * kBlock; }

std::runtime_error ArchiveError(const fs::path& path, const std::string& doing, archive* a) {
  const char* message = a ? archive_error_string(a) : nullptr;
  return std::runtime_error(path.string() + ": " + doing + (message ? std::string(": ") + message : std::string()));
}

// pread of exactly `size` bytes; false when the file is shorter.
bool ReadAt(int fd, std::uint64_t offset, std::size_t size, char* out) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::pread(fd, out + done, size - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

PackWriter::PackWriter(const fs::path& path, std::uint64_t offset) : path_(path) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) throw std::runtime_error(path.parent_path().string() + ": cannot create: " + ec.message());
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path.string() + ": cannot open for writing: " + std::strerror(errno));
  if (::ftruncate(fd_, static_cast<off_t>(offset)) != 0 || ::lseek(fd_, static_cast<off_t>(offset), SEEK_SET) < 0) {
    const int err = errno;
    ::close(fd_);
    throw std::runtime_error(path.string() + ": cannot cut back to byte " + std::to_string(offset) + ": " +
                             std::strerror(err));
  }
  archive_ = archive_write_new();
  // Unblocked, unpadded ustar: every byte depends on the members alone.
  if (!archive_ || archive_write_set_format_ustar(archive_) != ARCHIVE_OK ||
      archive_write_set_bytes_per_block(archive_, 0) != ARCHIVE_OK ||
      archive_write_set_bytes_in_last_block(archive_, 1) != ARCHIVE_OK ||
      archive_write_open_fd(archive_, fd_) != ARCHIVE_OK) {
    const auto error = ArchiveError(path, "cannot start writing the pack", archive_);
    if (archive_) archive_write_free(archive_);
    ::close(fd_);
    throw error;
  }
}

PackWriter::~PackWriter() {
  if (!finished_) {
    // A pack still being written keeps no end marker: libarchive would
    // write one on free unless the archive is marked failed first.
    archive_write_fail(archive_);
  }
  archive_write_free(archive_);
  ::close(fd_);
}

void PackWriter::Append(const PackMember& member) {
  if (finished_) throw std::logic_error(path_.string() + ": the pack is already finished");
  std::unique_ptr<archive_entry, void (*)(archive_entry*)> entry(archive_entry_new(), &archive_entry_free);
  archive_entry_set_pathname(entry.get(), member.name.c_str());
  archive_entry_set_filetype(entry.get(), AE_IFREG);
  archive_entry_set_perm(entry.get(), 0644);
  archive_entry_set_size(entry.get(), static_cast<la_int64_t>(member.bytes.size()));
  archive_entry_set_mtime(entry.get(), 0, 0);
  archive_entry_set_uid(entry.get(), 0);
  archive_entry_set_gid(entry.get(), 0);
  const std::string what = path_.string() + ":" + member.name;
  if (archive_write_header(archive_, entry.get()) != ARCHIVE_OK) throw ArchiveError(what, "cannot write", archive_);
  if (!member.bytes.empty() &&
      archive_write_data(archive_, member.bytes.data(), member.bytes.size()) != static_cast<la_ssize_t>(member.bytes.size())) {
    throw ArchiveError(what, "cannot write", archive_);
  }
  // Closing the entry writes its padding: the member is whole on disk.
  if (archive_write_finish_entry(archive_) != ARCHIVE_OK) throw ArchiveError(what, "cannot write", archive_);
  base::NoteFileWrite();
}

void PackWriter::Finish() {
  if (finished_) return;
  if (archive_write_close(archive_) != ARCHIVE_OK) throw ArchiveError(path_, "cannot finish the pack", archive_);
  finished_ = true;
  base::NoteFileWrite();
}

namespace {

// Lists the members libarchive reads from a, up to the end marker or a clean
// end of file; stops with scan.torn at a member the file cuts short.
void ScanMembers(archive* a, int fd, std::uint64_t file_size, const fs::path& path, PackScan& scan) {
  archive_entry* entry = nullptr;
  for (;;) {
    const int status = archive_read_next_header(a, &entry);
    if (status == ARCHIVE_EOF) return;
    const std::uint64_t header = scan.complete_bytes;
    if (status != ARCHIVE_OK) {
      // A header cut short by a crash, or zero bytes: a torn tail. Anything
      // a whole block long that libarchive refuses is corruption.
      char block[kBlock];
      if (file_size - header < kBlock || !ReadAt(fd, header, kBlock, block)) {
        scan.torn = true;
        return;
      }
      throw ArchiveError(path, "corrupt tar header at byte " + std::to_string(header), a);
    }
    const std::string name = archive_entry_pathname(entry) ? archive_entry_pathname(entry) : "";
    if (archive_entry_filetype(entry) != AE_IFREG || archive_format(a) != ARCHIVE_FORMAT_TAR_USTAR ||
        archive_read_header_position(a) != static_cast<la_int64_t>(header)) {
      throw std::runtime_error(path.string() + ": member '" + name + "' at byte " + std::to_string(header) +
                               " is not a plain ustar file as agpush writes them (pax, GNU or link headers)");
    }
    PackEntry e;
    e.name = name;
    e.size = static_cast<std::uint64_t>(archive_entry_size(entry));
    e.data = header + kBlock;
    e.end = e.data + Padded(e.size);
    if (e.end > file_size) {
      scan.torn = true;
      return;
    }
    scan.entries.push_back(e);
    scan.complete_bytes = e.end;
    if (archive_read_data_skip(a) != ARCHIVE_OK) throw ArchiveError(path, "cannot read member '" + name + "'", a);
  }
}

// libarchive ends at the marker, or at a clean end of file (a pack still
// being written); the marker is two zero blocks and nothing else.
void CheckEndMarker(int fd, std::uint64_t file_size, PackScan& scan) {
  const std::uint64_t tail = file_size - scan.complete_bytes;
  if (tail == 0) return;
  std::string rest(static_cast<std::size_t>(std::min<std::uint64_t>(tail, 2 * kBlock)), '\0');
  ReadAt(fd, scan.complete_bytes, rest.size(), rest.data());
  scan.finished = tail == 2 * kBlock && rest == std::string(2 * kBlock, '\0');
  scan.torn = !scan.finished;
}

}  // namespace

PackScan ScanPack(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw std::runtime_error(path.string() + ": missing pack");
  const std::uint64_t file_size = fs::file_size(path, ec);
  PackScan scan;
  // Less than a header (a crash before the first member was whole): libarchive
  // cannot even tell the format.
  if (file_size < kBlock) {
    scan.torn = file_size > 0;
    return scan;
  }
  const Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) throw std::runtime_error(path.string() + ": cannot open: " + std::strerror(errno));
  std::unique_ptr<archive, int (*)(archive*)> a(archive_read_new(), &archive_read_free);
  archive_read_support_format_tar(a.get());
  if (archive_read_open_fd(a.get(), fd.get(), 10240) != ARCHIVE_OK) {
    throw ArchiveError(path, "not a tar pack", a.get());
  }
  ScanMembers(a.get(), fd.get(), file_size, path, scan);
  if (!scan.torn) CheckEndMarker(fd.get(), file_size, scan);
  return scan;
}

std::string ReadPackMember(const fs::path& path, const PackEntry& entry) {
  const Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  const std::string what = path.string() + ":" + entry.name;
  if (fd.get() < 0) throw std::runtime_error(what + ": cannot open the pack: " + std::strerror(errno));
  std::string bytes(static_cast<std::size_t>(entry.size), '\0');
  if (!ReadAt(fd.get(), entry.data, bytes.size(), bytes.data())) {
    throw std::runtime_error(what + ": truncated (the pack ends inside the member)");
  }
  return bytes;
}

std::vector<PackMember> ReadPackMembers(const fs::path& path) {
  std::vector<PackMember> members;
  for (const PackEntry& e : ScanPack(path).entries) members.push_back({e.name, ReadPackMember(path, e)});
  return members;
}

}  // namespace agpush::pipeline
