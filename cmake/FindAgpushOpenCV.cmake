# Debian's partial OpenCV dev packages (libopencv-core-dev, -imgproc-dev,
# -imgcodecs-dev, -ml-dev) ship headers and libraries but no
# OpenCVConfig.cmake, so find_package(OpenCV) cannot be used. This module
# finds what is there and creates imported targets agpush_opencv::<module>.
#
#   find_package(AgpushOpenCV REQUIRED COMPONENTS core imgcodecs)
#
# Known components: core, imgproc, imgcodecs, ml. Each depends on core; the
# imported targets carry that dependency.
include(FindPackageHandleStandardArgs)

find_path(AgpushOpenCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)

set(_agpush_opencv_known core imgproc imgcodecs ml)
if(NOT AgpushOpenCV_FIND_COMPONENTS)
  set(AgpushOpenCV_FIND_COMPONENTS core)
endif()
# Every module needs core; find it even when only others are asked for.
set(_agpush_opencv_wanted core ${AgpushOpenCV_FIND_COMPONENTS})
list(REMOVE_DUPLICATES _agpush_opencv_wanted)

foreach(_c IN LISTS _agpush_opencv_wanted)
  if(NOT _c IN_LIST _agpush_opencv_known)
    message(FATAL_ERROR "FindAgpushOpenCV: unknown component '${_c}' (known: ${_agpush_opencv_known})")
  endif()
  find_library(AgpushOpenCV_${_c}_LIBRARY NAMES opencv_${_c})
  if(AgpushOpenCV_${_c}_LIBRARY AND AgpushOpenCV_INCLUDE_DIR)
    set(AgpushOpenCV_${_c}_FOUND TRUE)
    if(NOT TARGET agpush_opencv::${_c})
      add_library(agpush_opencv::${_c} UNKNOWN IMPORTED)
      set_target_properties(agpush_opencv::${_c} PROPERTIES
        IMPORTED_LOCATION "${AgpushOpenCV_${_c}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${AgpushOpenCV_INCLUDE_DIR}")
      if(NOT _c STREQUAL "core")
        set_property(TARGET agpush_opencv::${_c} APPEND PROPERTY INTERFACE_LINK_LIBRARIES agpush_opencv::core)
      endif()
    endif()
  else()
    set(AgpushOpenCV_${_c}_FOUND FALSE)
  endif()
  mark_as_advanced(AgpushOpenCV_${_c}_LIBRARY)
endforeach()
mark_as_advanced(AgpushOpenCV_INCLUDE_DIR)

find_package_handle_standard_args(AgpushOpenCV
  REQUIRED_VARS AgpushOpenCV_INCLUDE_DIR
  HANDLE_COMPONENTS)
