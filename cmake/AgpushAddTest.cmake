# agpush_add_test(<name> LIBS <libs...> [SOURCES <extra sources>])
# Builds <name>_test.cc in the current directory into one GoogleTest binary
# and registers each test case with ctest. Test data locations reach the code
# as compile definitions, never as paths guessed from the working directory.
# Every test is labelled with its binary's name (ctest -L, as in
# tools/scripts/sanitize.sh --quick).
function(agpush_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "LIBS;SOURCES;LABELS" ${ARGN})
  set(target ${name}_test)
  add_executable(${target} ${name}_test.cc ${ARG_SOURCES})
  agpush_set_target_defaults(${target})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} agpush_test_support GTest::gtest)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  if(AGPUSH_SANITIZE)
    math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * 5")  # instrumented code runs 2-5 times slower
  endif()
  gtest_discover_tests(${target}
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${target};${ARG_LABELS}"
               ENVIRONMENT "DISPLAY=")
endfunction()
