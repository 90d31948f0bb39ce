# The Python module's pytest suites, one ctest test per file, run by Debian's
# /usr/bin/python3 against the package assembled in the build tree. One
# fixture test generates the smoke dataset they share (with the CLI, which is
# what the binding must agree with).
set(AGPUSH_PYTEST_DIR ${CMAKE_BINARY_DIR}/python-tests)
set(AGPUSH_PYTEST_ENV
  PYTHONPATH=${CMAKE_BINARY_DIR}/python
  AGPUSH_CLI=$<TARGET_FILE:agpush>
  AGPUSH_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  AGPUSH_SHARED_DATA=${AGPUSH_SHARED_DIR}/data
  AGPUSH_PYTEST_DIR=${AGPUSH_PYTEST_DIR}
  # pytest's own plugins from pip or pyenv must not leak into Debian's python.
  PYTEST_DISABLE_PLUGIN_AUTOLOAD=1)

add_test(NAME python.smoke_dataset
  COMMAND ${CMAKE_COMMAND} -E env ${AGPUSH_PYTEST_ENV}
          /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/make_smoke_dataset.py)
set_tests_properties(python.smoke_dataset PROPERTIES FIXTURES_SETUP python_smoke TIMEOUT 300)

foreach(suite describe dataset model forest simulate example)
  add_test(NAME python.${suite}
    COMMAND ${CMAKE_COMMAND} -E env ${AGPUSH_PYTEST_ENV}
            /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py)
  set_tests_properties(python.${suite} PROPERTIES FIXTURES_REQUIRED python_smoke TIMEOUT 600)
endforeach()

# pip install's path on the build tree's module: a wheel, a venv, an import
# from outside the tree (install_wheel.py).
add_test(NAME python.install_wheel
  COMMAND ${CMAKE_COMMAND} -E env ${AGPUSH_PYTEST_ENV} PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}
          /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/install_wheel.py ${CMAKE_BINARY_DIR} ${AGPUSH_PYTEST_DIR}/wheel)
set_tests_properties(python.install_wheel PROPERTIES TIMEOUT 300)
