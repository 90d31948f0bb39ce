#pragma once
/// @file
/// The object cloud a subcommand describes (describe, predict, plan), read
/// from a PCD and checked before any descriptor runs, so that an error names
/// the file rather than an inner step.

#include "agpush/features/descriptor_input.h"
#include "agpush/features/object_cloud.h"

#include <string>

namespace agpush::cli {

/// features::LoadObjectCloud, then std::invalid_argument "PATH: the cloud has
/// N points; describing it needs at least k = 9 (the normals' neighbours)"
/// for a cloud too small for `normals`.
features::ObjectCloud LoadCloudToDescribe(const std::string& path, const features::NormalOptions& normals = {});

}  // namespace agpush::cli
