# ctest python_install: `cmake --install` into a fresh prefix, then the package
# imports from there (not from the build tree) and flies a short flight.
# Usage: cmake -DBUILD_DIR=... -DPREFIX=... -DPYTHON=... -DPKG_DIR=lib/python3.X/site-packages -P test_python_install.cmake
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${PREFIX}" RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
set(ENV{PYTHONPATH} "${PREFIX}/${PKG_DIR}")
execute_process(
  COMMAND "${PYTHON}" -c
    "import rmpcatch, sys; assert rmpcatch.__file__.startswith(sys.argv[1]), rmpcatch.__file__; r = rmpcatch.run(None, overrides={'scenario.duration_s': 0.2, 'detector.kind': 'analytic'}); print(r['outcome'], len(r['log']['t_s']))"
    "${PREFIX}"
  WORKING_DIRECTORY "${PREFIX}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed package failed: ${err}")
endif()
message(STATUS "installed package: ${out}")
file(REMOVE_RECURSE "${PREFIX}")
