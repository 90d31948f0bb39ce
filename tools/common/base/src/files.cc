#include "agpush/base/files.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace agpush::base {

std::string ReadTextFile(const std::string& path, const std::string& kind) {
  // An ifstream opens a directory and then reads nothing: say what it is.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw std::runtime_error(path + ": is a folder, expected a " + kind + " file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read " + kind + " file: " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string TemporaryPathFor(const std::string& path) { return path + ".tmp." + std::to_string(::getpid()); }

void WriteFileAtomically(const std::string& path, const std::string& content) {
  const std::string tmp = TemporaryPathFor(path);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  const std::size_t written = content.empty() ? 0 : std::fwrite(content.data(), 1, content.size(), f);
  int err = written == content.size() ? 0 : (errno != 0 ? errno : EIO);
  if (std::fflush(f) != 0 && err == 0) err = errno;
  if (std::fclose(f) != 0 && err == 0) err = errno;
  if (err == 0) NoteFileWrite();
  if (err == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) err = errno;
  if (err != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot write: " + std::strerror(err));
  }
  NoteFileWrite();
}

void RemoveOrphanedTemporaries(const std::string& dir) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const std::size_t at = name.rfind(".tmp.");
    if (at == std::string::npos || !entry.is_regular_file(ec)) continue;
    const long pid = std::strtol(name.c_str() + at + 5, nullptr, 10);
    if (pid <= 0) continue;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) std::filesystem::remove(entry.path(), ec);
  }
}

namespace {

std::atomic<long> g_file_writes{0};

// Read once: the hook must cost nothing per write when it is unset.
long CrashPoint() {
  static const long point = [] {
    const char* v = std::getenv("AGPUSH_CRASH_AFTER_WRITES");
    return v && *v ? std::strtol(v, nullptr, 10) : 0L;
  }();
  return point;
}

}  // namespace

void NoteFileWrite() {
  const long n = ++g_file_writes;
  if (n == CrashPoint()) std::raise(SIGKILL);
}

long FileWritesSoFar() { return g_file_writes.load(); }

}  // namespace agpush::base
