# Warnings are errors on agpush's own targets only; third-party headers are
# included as SYSTEM so their warnings never break the build.
function(agpush_set_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
endfunction()

# Adds agpush::<name> as an alias of agpush_<name> and exports it.
function(agpush_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_library(agpush_${name} ${ARG_SOURCES})
  add_library(agpush::${name} ALIAS agpush_${name})
  set_target_properties(agpush_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(agpush_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  agpush_set_target_defaults(agpush_${name})
  install(TARGETS agpush_${name} EXPORT agpushTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
