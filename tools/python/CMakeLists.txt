# The Python module, `import agpush`: the package tools/python/agpush (pure
# Python) around agpush._core, a pybind11 extension over agpush::pipeline.
# In the build tree the package is assembled in ${CMAKE_BINARY_DIR}/python;
# `cmake --install` puts it in Debian's dist-packages of the prefix.
set(PYBIND11_FINDPYTHON ON)
# Debian's own interpreter, the one apt's numpy and pytest belong to (a
# pyenv or venv python3 earlier on PATH would get a module it cannot load).
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the agpush module is built for")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(AGPUSH_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/agpush)
pybind11_add_module(agpush_python MODULE
  src/arguments.cc
  src/arrays.cc
  src/dataset.cc
  src/describe.cc
  src/forest.cc
  src/model.cc
  src/module.cc
  src/push_input.cc
  src/simulate.cc
)
agpush_set_target_defaults(agpush_python)
target_link_libraries(agpush_python PRIVATE agpush::pipeline agpush::features agpush::sim)
set_target_properties(agpush_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${AGPUSH_PYTHON_PACKAGE_DIR})
foreach(file __init__.py forest.py)
  configure_file(agpush/${file} ${AGPUSH_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()

# /usr/local/lib/python3.11/dist-packages for the default prefix: on
# Debian's sys.path (unlike lib/python3/dist-packages under /usr/local).
# `pip install .` (setup.py, scikit-build) sets it to tools/python, the
# package's source folder, which is where scikit-build collects it from.
set(AGPUSH_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the agpush package, relative to the prefix")
install(TARGETS agpush_python LIBRARY DESTINATION ${AGPUSH_PYTHON_INSTALL_DIR}/agpush COMPONENT python)
install(FILES agpush/__init__.py agpush/forest.py DESTINATION ${AGPUSH_PYTHON_INSTALL_DIR}/agpush COMPONENT python)
# The catalogues and meshes a scenario without `catalogue:` uses; the package
# points agpush at its own copy when it is imported (agpush/__init__.py).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${AGPUSH_PYTHON_INSTALL_DIR}/agpush/assets COMPONENT python
        PATTERN tools EXCLUDE)
# What scikit-build builds and installs for a wheel: the module and its assets only.
add_custom_target(install-python
  COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --component python
  DEPENDS agpush_python
  COMMENT "Installing the agpush Python package into ${CMAKE_INSTALL_PREFIX}/${AGPUSH_PYTHON_INSTALL_DIR}")
