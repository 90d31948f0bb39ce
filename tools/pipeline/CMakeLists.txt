# agpush::pipeline: what the CLI subcommands share above the three modules
# (the dataset format, generation, feature tables with their cache, evaluation
# and reports). It links all three modules; the modules never link it.
# The paper scenario is compiled in; editing it reconfigures.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/paper.yaml)
file(READ ${PROJECT_SOURCE_DIR}/scenarios/paper.yaml AGPUSH_PAPER_SCENARIO_TEXT)
set(AGPUSH_SCENARIOS_DIR ${PROJECT_SOURCE_DIR}/scenarios)
configure_file(src/generation/embedded_scenarios.cc.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenarios.cc @ONLY)

# The 3-D view of `agpush show --out X.html` inlines three.js (vendored,
# third_party/three/README.md) and its own script and style: compiled in as
# raw strings, so that editing one reconfigures. A page keeps each text in a
# <script> or <style> element, which `</script` or `<!--` would end or
# confuse, and a raw string ends at `)agpush_view"`: refused here.
set(AGPUSH_VIEW_FILES
  THREE_MODULE ${PROJECT_SOURCE_DIR}/third_party/three/three.module.min.js
  THREE_ORBIT ${PROJECT_SOURCE_DIR}/third_party/three/OrbitControls.js
  THREE_LICENCE ${PROJECT_SOURCE_DIR}/third_party/three/LICENSE
  SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/src/dataset/sample_view.js
  STYLE ${CMAKE_CURRENT_SOURCE_DIR}/src/dataset/sample_view.css)
while(AGPUSH_VIEW_FILES)
  list(POP_FRONT AGPUSH_VIEW_FILES name file)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(READ ${file} text)
  string(TOLOWER "${text}" lower)
  foreach(bad "</script" "<!--" ")agpush_view\"")
    string(FIND "${lower}" "${bad}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${file}: holds '${bad}', which the pages of agpush show cannot inline")
    endif()
  endforeach()
  set(AGPUSH_VIEW_${name} "${text}")
endwhile()
configure_file(src/dataset/embedded_view.cc.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_view.cc @ONLY)

agpush_add_library(pipeline SOURCES
  src/catalogue/catalogue_check.cc
  src/catalogue/catalogue_import.cc
  src/catalogue/mesh_files.cc
  src/catalogue/urdf_object.cc
  src/dataset/consistency.cc
  src/dataset/convert.cc
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_view.cc
  src/dataset/derived_folder.cc
  src/dataset/feature_packs.cc
  src/dataset/inspect.cc
  src/dataset/layout.cc
  src/dataset/merge.cc
  src/dataset/meta.cc
  src/dataset/poses_csv.cc
  src/dataset/reader.cc
  src/dataset/sample_picture.cc
  src/dataset/sample_view.cc
  src/dataset/sample_source.cc
  src/dataset/samples_csv.cc
  src/dataset/samples_writer.cc
  src/dataset/tar_pack.cc
  src/dataset/targets.cc
  src/evaluation/cloud_statistics.cc
  src/evaluation/compare.cc
  src/evaluation/describe_sample.cc
  src/evaluation/evaluation.cc
  src/evaluation/feature_cache.cc
  src/evaluation/feature_table.cc
  src/evaluation/paper_reference.cc
  src/evaluation/regression.cc
  src/model/model_file.cc
  src/model/plan_evaluation.cc
  src/model/plan_evaluation_report.cc
  src/model/planning.cc
  src/model/push_input.cc
  src/model/training.cc
  src/evaluation/report.cc
  src/generation/embedded_paper.cc
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenarios.cc
  src/generation/generator.cc
  src/generation/model_cache.cc
  src/generation/object_split.cc
  src/generation/sample.cc
  src/generation/import_real.cc
  src/generation/assets.cc
  src/generation/depth_frame.cc
  src/generation/scenario.cc
  src/generation/scenario_fields.cc
  src/sweep.cc
  src/sweep_axes.cc
  src/unseen_plan_eval.cc
  src/unseen_sweep.cc
  src/version.cc
  ${CMAKE_CURRENT_BINARY_DIR}/git_describe.cc
)
target_link_libraries(agpush_pipeline PUBLIC agpush::base agpush::features agpush::sim agpush::learning
  PRIVATE agpush::yaml agpush::figures agpush_opencv::calib3d agpush_opencv::imgproc agpush_opencv::core PkgConfig::URDFDOM PkgConfig::CONSOLE_BRIDGE PkgConfig::LIBARCHIVE meshoptimizer::meshoptimizer)
# ROS 1 bags for import-real (bag_reader.h): an optional component, built
# when Debian's ROS libraries are installed (about 80 packages, so outside
# the runtime profile of tools/install-deps.sh; --test has them).
option(AGPUSH_WITH_ROSBAG "Read ROS bags in import-real when the ROS libraries are found" ON)
set(AGPUSH_ROSBAG_FOUND OFF)
if(AGPUSH_WITH_ROSBAG)
  # Found directly: Debian's rosbag_storage.pc requires a pluginlib.pc that
  # no package the reader needs ships.
  set(AGPUSH_ROS_LIBRARIES "")
  foreach(lib rosbag_storage roslz4 roscpp_serialization rostime cpp_common tf2 console_bridge boost_filesystem)
    find_library(AGPUSH_ROS_${lib}_LIBRARY NAMES ${lib})
    mark_as_advanced(AGPUSH_ROS_${lib}_LIBRARY)
    if(AGPUSH_ROS_${lib}_LIBRARY)
      list(APPEND AGPUSH_ROS_LIBRARIES ${AGPUSH_ROS_${lib}_LIBRARY})
    else()
      set(AGPUSH_ROS_MISSING ON)
    endif()
  endforeach()
  find_path(AGPUSH_ROS_INCLUDE_DIR NAMES rosbag/bag.h)
  mark_as_advanced(AGPUSH_ROS_INCLUDE_DIR)
  # rosbag/bag.h includes pluginlib, which includes class_loader, rcpputils,
  # rcutils and ament_index_cpp: Debian installs each one level down
  # (/usr/include/pluginlib/pluginlib/...).
  set(AGPUSH_ROS_INCLUDE_DIRS ${AGPUSH_ROS_INCLUDE_DIR})
  foreach(dir pluginlib class_loader rcpputils rcutils ament_index_cpp)
    if(IS_DIRECTORY "${AGPUSH_ROS_INCLUDE_DIR}/${dir}/${dir}")
      list(APPEND AGPUSH_ROS_INCLUDE_DIRS "${AGPUSH_ROS_INCLUDE_DIR}/${dir}")
    else()
      set(AGPUSH_ROS_MISSING ON)
    endif()
  endforeach()
  if(NOT AGPUSH_ROS_MISSING AND AGPUSH_ROS_INCLUDE_DIR)
    set(AGPUSH_ROSBAG_FOUND ON)
    foreach(header sensor_msgs/Image.h sensor_msgs/PointCloud2.h geometry_msgs/PointStamped.h tf2_msgs/TFMessage.h
                   tf2/buffer_core.h)
      if(NOT EXISTS "${AGPUSH_ROS_INCLUDE_DIR}/${header}")
        set(AGPUSH_ROSBAG_FOUND OFF)
      endif()
    endforeach()
  endif()
endif()
set(AGPUSH_ROSBAG_BUILT ${AGPUSH_ROSBAG_FOUND} CACHE INTERNAL "Whether import-real reads ROS bags (for the tests)")
if(AGPUSH_ROSBAG_FOUND)
  message(STATUS "agpush: ROS bag import on (librosbag, sensor_msgs, geometry_msgs, tf2)")
  target_sources(agpush_pipeline PRIVATE src/generation/bag_reader.cc)
  target_include_directories(agpush_pipeline SYSTEM PRIVATE ${AGPUSH_ROS_INCLUDE_DIRS})
  target_link_libraries(agpush_pipeline PRIVATE ${AGPUSH_ROS_LIBRARIES})
else()
  message(STATUS "agpush: ROS bag import off (install librosbag-dev libsensor-msgs-dev libgeometry-msgs-dev libtf2-dev libtf2-msgs-dev)")
  target_sources(agpush_pipeline PRIVATE src/generation/bag_reader_unavailable.cc)
endif()

# Scenarios default to agpush's own object catalogue. On assets.cc alone, so
# that moving the checkout recompiles one file.
set_source_files_properties(src/generation/assets.cc PROPERTIES
  COMPILE_DEFINITIONS AGPUSH_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

add_custom_target(agpush_git_describe
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/git_describe.cc
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/git_describe.cc
          -P ${PROJECT_SOURCE_DIR}/cmake/AgpushGitDescribe.cmake
  COMMENT "Recording git describe")
add_dependencies(agpush_pipeline agpush_git_describe)
target_compile_definitions(agpush_pipeline PRIVATE AGPUSH_VERSION="${PROJECT_VERSION}")
