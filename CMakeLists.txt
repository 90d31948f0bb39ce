cmake_minimum_required(VERSION 3.22)
# C is enabled on purpose: PCL's config pulls in MPI::MPI_C through VTK's
# dependency chain, and the generate step fails in a CXX-only project.
project(agpush VERSION 0.1.0 LANGUAGES C CXX)

option(AGPUSH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(AGPUSH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(AGPUSH_BUILD_PYTHON "Build the Python module (tools/python, pybind11)" ON)

# The checking trees of tools/test.sh: --sanitize builds build-asan
# (address,undefined) and build-tsan (thread); --fuzz adds the libFuzzer
# targets of tests/fuzz to build-asan (clang only). Every agpush target and
# test gets the flags; third-party libraries stay uninstrumented.
set(AGPUSH_SANITIZE "" CACHE STRING "Sanitizers for agpush's own code: address,undefined or thread")
option(AGPUSH_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(AGPUSH_SANITIZE)
  add_compile_options(-fsanitize=${AGPUSH_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${AGPUSH_SANITIZE})
endif()
if(AGPUSH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AGPUSH_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(AgpushTargetDefaults)
include(GNUInstallDirs)

# PCL's config otherwise drags VTK (and through it MPI and Qt) into every
# consumer; agpush uses no PCL visualisation.
set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)
find_package(PCL 1.12 REQUIRED COMPONENTS common io features filters kdtree search octree sample_consensus segmentation)
# PCL's variables once, as a target: features and sim both use PCL types in
# their public headers and link it themselves.
add_library(agpush_pcl INTERFACE)
add_library(agpush::pcl ALIAS agpush_pcl)
set_target_properties(agpush_pcl PROPERTIES EXPORT_NAME pcl)
target_link_libraries(agpush_pcl INTERFACE ${PCL_LIBRARIES})
target_include_directories(agpush_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
target_compile_definitions(agpush_pcl INTERFACE ${PCL_DEFINITIONS})
install(TARGETS agpush_pcl EXPORT agpushTargets)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)  # reading depth PNGs and writing figures (base/png.h)
# Debian's BulletConfig.cmake has broken relative include paths; pkg-config's
# file is right. Double precision: poses and contact points are stored as
# doubles, and float32 rounding at 1 m from the origin is ~0.1 um per step.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
# OSMesa exports the gl* entry points itself; libGL is never linked, so
# nothing needs a display (or GLX) at run time.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# The deflate library of agpush's own depth PNG writer (sim/png_encoder.h):
# 3-4x zlib's speed at the same size, which libpng cannot use.
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
# URDF import (agpush catalogue import): urdfdom parses, console_bridge is
# where it reports, which agpush redirects into its own errors.
pkg_check_modules(LIBARCHIVE REQUIRED IMPORTED_TARGET libarchive)  # the tar layout's packs
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(CONSOLE_BRIDGE REQUIRED IMPORTED_TARGET console_bridge)
# Simplifies scanned visual meshes for the committed catalogue (mesh_files.h).
find_package(meshoptimizer REQUIRED)
# The descriptors' kd-tree (features/neighbour_search.h): single-threaded, no OpenMP.
find_package(nanoflann REQUIRED)
find_package(AgpushOpenCV REQUIRED COMPONENTS core imgproc ml calib3d)  # ml: the RTrees backend; calib3d: undistorting recorded depth

# Bottom-up: each layer uses only those above it in this list.
add_subdirectory(tools/common)  # base, yaml: the bottom layer
add_subdirectory(features)
add_subdirectory(sim)
add_subdirectory(learning)
add_subdirectory(tools/pipeline)
# The CLI. Its binary stays build/tools/agpush (the README's, the tests' and
# the scripts' path), so the folder's build tree is named otherwise.
add_subdirectory(tools/agpush ${PROJECT_BINARY_DIR}/tools/cli)
if(AGPUSH_BUILD_PYTHON)
  add_subdirectory(tools/python)
endif()

if(AGPUSH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  # Reading PNGs back with another decoder than agpush's own.
  find_package(AgpushOpenCV REQUIRED COMPONENTS core imgproc ml calib3d imgcodecs)
  include(AgpushAddTest)
  add_subdirectory(tests)
endif()

install(EXPORT agpushTargets NAMESPACE agpush:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/agpush)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/agpushConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/agpushConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/agpush)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/agpushConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/agpushConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/agpushConfigVersion.cmake"
              cmake/FindAgpushOpenCV.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/agpush)
