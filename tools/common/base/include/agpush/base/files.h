#pragma once
/// @file
/// Whole-file reads, and crash-safe writes: every agpush output is written to
/// a temporary file beside its destination and renamed over it, so that a
/// reader (or a rerun after kill -9) sees either the old file or the complete
/// new one, never a truncated one.

#include <string>

namespace agpush::base {

/// Reads a whole file; throws std::runtime_error "<path>: cannot read <kind> file".
std::string ReadTextFile(const std::string& path, const std::string& kind);

/// The temporary name WriteFileAtomically uses for `path`: "<path>.tmp.<pid>".
std::string TemporaryPathFor(const std::string& path);

/// Writes `content` to `path` through TemporaryPathFor(path) and rename(2).
/// Throws std::runtime_error naming the path and the system error (e.g. "No
/// space left on device"); the temporary file is removed and an existing
/// `path` is left untouched.
void WriteFileAtomically(const std::string& path, const std::string& content);

/// Removes the temporary files ("<name>.tmp.<pid>[.<thread>]") directly in
/// `dir` whose process is gone: what a killed writer left behind. Files of a
/// live process (another agpush writing there now) are kept. Errors are
/// ignored: the litter is harmless, only untidy.
void RemoveOrphanedTemporaries(const std::string& dir);

/// The crash-anywhere test hook. Every agpush file write calls this twice:
/// once when the temporary file is complete, once after the rename (appends
/// to samples.csv count once). When the environment variable
/// AGPUSH_CRASH_AFTER_WRITES=N is set, the N-th call kills the process with
/// SIGKILL, as a power cut or kill -9 would, leaving what is on disk exactly
/// as it is at that point. Unset (always, outside tests), it only counts.
void NoteFileWrite();

/// The calls to NoteFileWrite so far in this process (for the tests that
/// choose their crash points).
long FileWritesSoFar();

}  // namespace agpush::base
