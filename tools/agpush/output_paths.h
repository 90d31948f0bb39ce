#pragma once
/// @file
/// An output that is one of the command's inputs is refused before anything
/// runs: `train --dataset D --out D/samples.csv` would replace the dataset's
/// table, `predict --model M --out M` the model. Paths are compared after
/// resolving symlinks and `..` (and by inode for hard links), and an output
/// inside an input dataset's folder is refused as well: only generate and
/// merge write into a dataset folder, and only into their own OUT.

#include <string>
#include <vector>

namespace agpush::cli {

struct InputPath {
  enum class Kind { kFile, kDataset };
  std::string flag;  ///< as the user typed it: "--cloud", "SHARD_DIR"
  std::string path;  ///< "" when the flag was not given (skipped)
  Kind kind = Kind::kFile;
};

/// Throws std::invalid_argument "<command>: <out_flag> <out> is <flag>'s
/// file ..." or "... lies inside the <flag> dataset <path> ...".
void RefuseOutputOverInputs(const std::string& command, const std::string& out_flag, const std::string& out,
                            const std::vector<InputPath>& inputs);

/// For merge: OUT may not be a shard, lie inside one, or hold one (a merge
/// that restarts empties OUT).
void RefuseOverlappingFolders(const std::string& command, const std::string& out_flag, const std::string& out,
                              const std::vector<InputPath>& inputs);

/// Creates the output folder (and its parents) and checks it can be written,
/// before a long computation: std::invalid_argument "<command>: <flag> <dir>:
/// cannot create the folder: <reason>" or "... is not writable: <reason>".
void EnsureWritableFolder(const std::string& command, const std::string& flag, const std::string& dir);

}  // namespace agpush::cli
