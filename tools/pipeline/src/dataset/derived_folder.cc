#include "agpush/pipeline/dataset/derived_folder.h"

#include "agpush/base/files.h"

#include <stdexcept>

namespace agpush::pipeline {
namespace fs = std::filesystem;

namespace {

fs::path InProgressMarker(const std::string& command, const std::string& out_dir) {
  return fs::path(out_dir) / ("." + command + "-in-progress");
}

// Also true when a crash came before the marker's rename: then the folder
// holds nothing but the marker's temporary file.
bool WasCutShort(const std::string& command, const std::string& out_dir) {
  std::error_code ec;
  if (fs::is_regular_file(InProgressMarker(command, out_dir), ec)) return true;
  const std::string prefix = InProgressMarker(command, out_dir).filename().string() + ".tmp.";
  for (const auto& entry : fs::directory_iterator(out_dir, ec)) {
    if (entry.path().filename().string().rfind(prefix, 0) != 0) return false;
  }
  return !ec;
}

}  // namespace

void LinkOrCopy(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_directories(to.parent_path(), ec);
  fs::create_hard_link(from, to, ec);
  if (!ec) {
    base::NoteFileWrite();
    return;
  }
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(to, ec);
    throw std::runtime_error(to.string() + ": cannot write: " + why);
  }
  base::NoteFileWrite();
}

// Every file an interrupted run left is one the rerun writes again.
void PrepareDerivedFolder(const std::string& command, const std::string& out_dir,
                          const std::vector<std::string>& inputs) {
  std::error_code ec;
  if (fs::exists(out_dir, ec) && !(fs::is_directory(out_dir, ec) && fs::is_empty(out_dir, ec))) {
    if (!fs::is_directory(out_dir, ec) || !WasCutShort(command, out_dir)) {
      throw std::invalid_argument(command + ": " + out_dir + " exists and is not an empty directory");
    }
    for (const auto& entry : fs::directory_iterator(out_dir)) fs::remove_all(entry.path(), ec);
    if (ec) throw std::runtime_error(out_dir + ": cannot clear the interrupted " + command + ": " + ec.message());
  }
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create: " + ec.message());
  std::string list;
  for (const auto& d : inputs) list += d + "\n";
  base::WriteFileAtomically(InProgressMarker(command, out_dir).string(), list);
}

void FinishDerivedFolder(const std::string& command, const std::string& out_dir) {
  std::error_code ec;
  fs::remove(InProgressMarker(command, out_dir), ec);
  if (ec) throw std::runtime_error(InProgressMarker(command, out_dir).string() + ": cannot remove: " + ec.message());
}

}  // namespace agpush::pipeline
