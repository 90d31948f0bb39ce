#pragma once
/// @file
/// The output folder of a command that builds a dataset from others (merge,
/// convert): it must be new or empty, and a run that was cut short restarts
/// from the beginning. OUT/.<command>-in-progress is written first and
/// removed last, so a folder holding it is such a run: a rerun empties it.

#include <filesystem>
#include <string>
#include <vector>

namespace agpush::pipeline {

/// Creates `out_dir` (or empties an interrupted run's) and writes the
/// marker, listing the inputs. Throws std::invalid_argument "<command>: OUT
/// exists and is not an empty directory" for anyone else's folder.
void PrepareDerivedFolder(const std::string& command, const std::string& out_dir,
                          const std::vector<std::string>& inputs);

/// Removes the marker: the folder is complete.
void FinishDerivedFolder(const std::string& command, const std::string& out_dir);

/// Hard-links `from` to `to` (creating its folder), or copies it when the
/// file system cannot link; one base::NoteFileWrite.
void LinkOrCopy(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace agpush::pipeline
