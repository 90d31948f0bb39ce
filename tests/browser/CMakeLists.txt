# The 3-D view of `agpush show --out X.html` in Debian's chromium, headless
# (view3d_test.sh; skipped only without chromium).
add_test(NAME browser.view3d
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view3d_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:agpush>
          ${PROJECT_BINARY_DIR}/test-scratch/browser)
set_tests_properties(browser.view3d PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS browser)
