#pragma once
/// @file
/// What every page of `agpush show --out X.html` inlines, built into the
/// binary by CMake (tools/pipeline/CMakeLists.txt) so that agpush writes a
/// page with no network, Node or files beside it.

namespace agpush::pipeline {

const char* ThreeModuleText();          ///< third_party/three/three.module.min.js (r170)
const char* ThreeOrbitControlsText();   ///< third_party/three/OrbitControls.js
const char* ThreeLicenceText();         ///< third_party/three/LICENSE
const char* ViewScriptText();           ///< tools/pipeline/src/dataset/sample_view.js
const char* ViewStyleText();            ///< tools/pipeline/src/dataset/sample_view.css

}  // namespace agpush::pipeline
