#include "agpush/output_paths.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace agpush::cli {
namespace {

namespace fs = std::filesystem;

fs::path Resolved(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::absolute(path).lexically_normal() : p;
}

bool SameFile(const fs::path& a, const fs::path& b) {
  if (a == b) return true;
  std::error_code ec;
  return fs::equivalent(a, b, ec) && !ec;
}

// `inner` is `outer` or lies below it.
bool Within(const fs::path& inner, const fs::path& outer) {
  auto o = outer.begin();
  auto i = inner.begin();
  for (; o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

}  // namespace

void RefuseOutputOverInputs(const std::string& command, const std::string& out_flag, const std::string& out,
                            const std::vector<InputPath>& inputs) {
  if (out.empty()) return;
  const fs::path o = Resolved(out);
  for (const InputPath& in : inputs) {
    if (in.path.empty()) continue;
    const fs::path i = Resolved(in.path);
    if (SameFile(o, i)) {
      throw std::invalid_argument(command + ": " + out_flag + " " + out + " is the " + in.flag + " input " + in.path +
                                  "; writing it would replace what the command reads. Choose another " + out_flag);
    }
    if (in.kind == InputPath::Kind::kDataset && Within(o, i)) {
      throw std::invalid_argument(command + ": " + out_flag + " " + out + " lies inside the " + in.flag + " dataset " +
                                  in.path + "; only generate and merge write into a dataset folder. Choose an " +
                                  out_flag + " outside it");
    }
  }
}

void RefuseOverlappingFolders(const std::string& command, const std::string& out_flag, const std::string& out,
                              const std::vector<InputPath>& inputs) {
  RefuseOutputOverInputs(command, out_flag, out, inputs);
  const fs::path o = Resolved(out);
  for (const InputPath& in : inputs) {
    if (!in.path.empty() && Within(Resolved(in.path), o)) {
      throw std::invalid_argument(command + ": the " + in.flag + " " + in.path + " lies inside " + out_flag + " " +
                                  out + ", which " + command + " may empty; choose an " + out_flag + " outside it");
    }
  }
}

void EnsureWritableFolder(const std::string& command, const std::string& flag, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw std::invalid_argument(command + ": " + flag + " " + dir + ": cannot create the folder: " +
                                (ec ? ec.message() : "a file of that name exists"));
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw std::invalid_argument(command + ": " + flag + " " + dir + " is not writable: " + std::strerror(errno));
  }
}

}  // namespace agpush::cli
