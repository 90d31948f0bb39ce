# agpush::base: the helpers every module may use, at the bottom of the
# dependency graph (CSV, numbers, files, hashing and seeding, the worker pool,
# names, PNG reading and figure writing). It links the standard library,
# Threads and (privately) libpng.
agpush_add_library(base SOURCES
  src/check.cc
  src/csv.cc
  src/files.cc
  src/hash.cc
  src/names.cc
  src/npy.cc
  src/numbers.cc
  src/option_error.cc
  src/parallel.cc
  src/png.cc
)
target_link_libraries(agpush_base PUBLIC Threads::Threads PRIVATE PNG::PNG)
