# The bottom layer: base (standard library, Threads, libpng privately) and
# yaml (yaml-cpp), which every other target may use.
add_subdirectory(base)
add_subdirectory(yaml)
