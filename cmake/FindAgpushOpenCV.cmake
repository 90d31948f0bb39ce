# FindAgpushOpenCV: Debian's partial OpenCV dev packages (libopencv-core-dev,
# -imgproc-dev, -imgcodecs-dev, -ml-dev) ship headers and libraries but no
# OpenCVConfig.cmake (that comes only with the full libopencv-dev), so
# find_package(OpenCV) fails. This finds them directly.
#
#   find_package(AgpushOpenCV REQUIRED COMPONENTS core imgproc imgcodecs ml)
#
# defines an imported target agpush_opencv::<component> per component found
# (each links the core one) and sets AgpushOpenCV_FOUND,
# AgpushOpenCV_INCLUDE_DIR and AgpushOpenCV_<component>_FOUND.

find_path(AgpushOpenCV_INCLUDE_DIR
  NAMES opencv2/core.hpp
  PATH_SUFFIXES opencv4
  DOC "Directory holding opencv2/core.hpp (Debian: /usr/include/opencv4)")

if(NOT AgpushOpenCV_FIND_COMPONENTS)
  set(AgpushOpenCV_FIND_COMPONENTS core)
endif()
# Every module depends on core; find it even when not asked for.
set(_agpush_opencv_components ${AgpushOpenCV_FIND_COMPONENTS})
list(APPEND _agpush_opencv_components core)
list(REMOVE_DUPLICATES _agpush_opencv_components)

foreach(_comp IN LISTS _agpush_opencv_components)
  find_library(AgpushOpenCV_${_comp}_LIBRARY NAMES opencv_${_comp}
    DOC "OpenCV ${_comp} library")
  if(AgpushOpenCV_INCLUDE_DIR AND AgpushOpenCV_${_comp}_LIBRARY
     AND EXISTS "${AgpushOpenCV_INCLUDE_DIR}/opencv2/${_comp}.hpp")
    set(AgpushOpenCV_${_comp}_FOUND TRUE)
  else()
    set(AgpushOpenCV_${_comp}_FOUND FALSE)
  endif()
  mark_as_advanced(AgpushOpenCV_${_comp}_LIBRARY)
endforeach()
mark_as_advanced(AgpushOpenCV_INCLUDE_DIR)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(AgpushOpenCV
  REQUIRED_VARS AgpushOpenCV_INCLUDE_DIR AgpushOpenCV_core_LIBRARY
  HANDLE_COMPONENTS)

if(AgpushOpenCV_FOUND)
  foreach(_comp IN LISTS _agpush_opencv_components)
    if(AgpushOpenCV_${_comp}_FOUND AND NOT TARGET agpush_opencv::${_comp})
      add_library(agpush_opencv::${_comp} UNKNOWN IMPORTED)
      set_target_properties(agpush_opencv::${_comp} PROPERTIES
        IMPORTED_LOCATION "${AgpushOpenCV_${_comp}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${AgpushOpenCV_INCLUDE_DIR}")
      if(NOT _comp STREQUAL "core")
        set_property(TARGET agpush_opencv::${_comp} APPEND PROPERTY
          INTERFACE_LINK_LIBRARIES agpush_opencv::core)
      endif()
    endif()
  endforeach()
endif()
unset(_agpush_opencv_components)
