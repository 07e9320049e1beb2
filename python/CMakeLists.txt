# python/: the gnplab Python package. The extension module gnplab._gnplab (pybind11) and the
# package's Python files land together in build/python/gnplab, so `PYTHONPATH=build/python`
# imports the build; `cmake --install` puts the package into GNPLAB_PYTHON_INSTALL_DIR.
# NO_EXTRAS: no link-time optimisation (it doubles the link time and warns falsely in libstdc++).
pybind11_add_module(_gnplab NO_EXTRAS src/module.cpp src/env.cpp src/runs.cpp)
target_link_libraries(_gnplab PRIVATE gnplab_experiment gnplab_warnings)
target_include_directories(_gnplab PRIVATE ${PROJECT_SOURCE_DIR})
set(GNPLAB_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
set_target_properties(_gnplab PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GNPLAB_PYTHON_DIR}/gnplab)

file(GLOB GNPLAB_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gnplab/*.py)
set(GNPLAB_PY_COPIES "")
foreach(source IN LISTS GNPLAB_PY_SOURCES)
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${GNPLAB_PYTHON_DIR}/gnplab/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${GNPLAB_PYTHON_DIR}/gnplab/${name}
                     DEPENDS ${source})
  list(APPEND GNPLAB_PY_COPIES ${GNPLAB_PYTHON_DIR}/gnplab/${name})
endforeach()
# What the package was built for, for the message of an import from another interpreter.
file(CONFIGURE OUTPUT ${GNPLAB_PYTHON_DIR}/gnplab/_build.py CONTENT
     "\"\"\"Written by CMake: the interpreter gnplab was built for.\"\"\"\nPYTHON_EXECUTABLE = \"${Python3_EXECUTABLE}\"\n")
add_custom_target(gnplab_python ALL DEPENDS ${GNPLAB_PY_COPIES} _gnplab)

if(GNPLAB_INSTALL)
  set(GNPLAB_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "Where `cmake --install` puts the gnplab Python package")
  install(TARGETS _gnplab LIBRARY DESTINATION ${GNPLAB_PYTHON_INSTALL_DIR}/gnplab)
  install(FILES ${GNPLAB_PY_SOURCES} ${GNPLAB_PYTHON_DIR}/gnplab/_build.py DESTINATION ${GNPLAB_PYTHON_INSTALL_DIR}/gnplab)
endif()

# pytest, one ctest entry per test file (ctest -j runs them side by side), label `python`.
if(GNPLAB_BUILD_TESTS)
  file(GLOB GNPLAB_PY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test IN LISTS GNPLAB_PY_TESTS)
    get_filename_component(name ${test} NAME_WE)
    add_test(NAME python.${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)  # not python/: its gnplab/ has no _gnplab
    # pytest exits with 5 when nothing ran (test_gymnasium.py without gymnasium): ctest says skipped.
    set_tests_properties(python.${name} PROPERTIES LABELS python SKIP_RETURN_CODE 5
                         ENVIRONMENT "PYTHONPATH=${GNPLAB_PYTHON_DIR};GNPLAB_EXE=$<TARGET_FILE:gnplab>;GNPLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
