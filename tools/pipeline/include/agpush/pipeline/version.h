#pragma once
/// @file
/// What every output records about the code that made it.

namespace agpush::pipeline {

/// The project version, e.g. "0.1.0".
const char* AgpushVersion();
/// `git describe --always --dirty --tags` of the source tree at build time
/// ("unknown" outside a git checkout).
const char* AgpushGitDescribe();

}  // namespace agpush::pipeline
