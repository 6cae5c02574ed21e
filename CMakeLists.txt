cmake_minimum_required(VERSION 3.18)
project(rmpcatch VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RMPCATCH_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(RMPCATCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RMPCATCH_BUILD_BENCH "Build the Google Benchmark executables" ON)
# The math layers (rmp/, planner/, control/, estimation/) need only Eigen; turning this off
# builds and tests them on a machine without MuJoCo/OSMesa.
option(RMPCATCH_WITH_MUJOCO "Build the MuJoCo-based layers (sim, render, flight, config, runner, campaign, app)" ON)

# The Python module `rmpcatch` (python/, src/python/; docs/PYTHON.md): pybind11 and
# the interpreter from Debian (scripts/setup.sh), nothing downloaded. Default ON
# when they are found, except in the sanitizer build: an ASan-built extension
# cannot be imported into an interpreter that is not built with ASan.
set(_rmpcatch_python_default OFF)
if(RMPCATCH_WITH_MUJOCO)
  # Debian's interpreter: python3-numpy and python3-pytest are installed for it,
  # whatever python3 comes first on PATH (e.g. a pyenv shim).
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter OPTIONAL_COMPONENTS Development.Module)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND AND Python3_Development.Module_FOUND AND NOT RMPCATCH_SANITIZE)
    set(_rmpcatch_python_default ON)
  endif()
endif()
option(RMPCATCH_PYTHON "Build the Python module rmpcatch (pybind11; docs/PYTHON.md)" ${_rmpcatch_python_default})
if(RMPCATCH_PYTHON)
  if(NOT RMPCATCH_WITH_MUJOCO OR NOT pybind11_FOUND OR NOT Python3_Development.Module_FOUND)
    message(FATAL_ERROR "RMPCATCH_PYTHON needs RMPCATCH_WITH_MUJOCO, pybind11 (pybind11-dev) and the Python 3 headers (python3-dev)")
  endif()
  # The layers' static libraries are linked into the extension module.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(RMPCATCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # GCC 12's -Wmaybe-uninitialized gives false positives inside libstdc++
  # (<regex>, <functional>) once the sanitizers instrument it; the Release
  # build keeps the warning.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

include(cmake/embed.cmake)

# Which layers each layer may include (a lower layer never includes a higher
# one; ../shared/STYLE.md). Checked at configure time over include/ and src/.
set(RMPCATCH_LAYER_DEPS
  "common:"
  "rmp:common"
  "planner:rmp,common"
  "control:common"
  "perception:common"
  "estimation:common"
  "sim:common"
  "render:sim,perception,common"
  "flight:planner,control,perception,estimation,sim,render,rmp,common"
  "config:flight,planner,control,perception,estimation,sim,render,rmp,common"
  "runner:config,flight,planner,control,perception,estimation,sim,render,rmp,common"
  "campaign:runner,config,flight,planner,control,perception,estimation,sim,render,rmp,common"
  "app:campaign,runner,config,flight,planner,control,perception,estimation,sim,render,rmp,common"
  "python:campaign,runner,config,flight,planner,control,perception,estimation,sim,render,rmp,common")
foreach(_entry ${RMPCATCH_LAYER_DEPS})
  string(REPLACE ":" ";" _parts "${_entry}")
  list(GET _parts 0 _layer)
  list(LENGTH _parts _np)
  set(_allowed "${_layer}")
  if(_np GREATER 1)
    list(GET _parts 1 _deps)
    string(REPLACE "," ";" _deps "${_deps}")
    list(APPEND _allowed ${_deps})
  endif()
  file(GLOB _files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/rmpcatch/${_layer}/*
                                     ${PROJECT_SOURCE_DIR}/src/${_layer}/*)
  foreach(_f ${_files})
    file(STRINGS ${_f} _incs REGEX "^#include \"rmpcatch/[a-z_]+/")
    foreach(_inc ${_incs})
      string(REGEX REPLACE "^#include \"rmpcatch/([a-z_]+)/.*" "\\1" _used "${_inc}")
      list(FIND _allowed "${_used}" _ok)
      if(_ok EQUAL -1)
        message(FATAL_ERROR "${_f}: layer '${_layer}' includes rmpcatch/${_used}/ (allowed: ${_allowed})")
      endif()
    endforeach()
  endforeach()
endforeach()

# One static library per layer (see ../shared/STYLE.md). Sources are globbed so
# that adding a file to a layer needs no edit here.
function(rmpcatch_layer name)
  file(GLOB _srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  if(_srcs)
    add_library(rmpcatch_${name} STATIC ${_srcs})
    target_include_directories(rmpcatch_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
    target_link_libraries(rmpcatch_${name} PUBLIC ${ARGN})
  else()  # header-only so far
    add_library(rmpcatch_${name} INTERFACE)
    target_include_directories(rmpcatch_${name} INTERFACE ${PROJECT_SOURCE_DIR}/include)
    target_link_libraries(rmpcatch_${name} INTERFACE ${ARGN})
  endif()
endfunction()

rmpcatch_layer(common Eigen3::Eigen)
rmpcatch_layer(rmp rmpcatch_common)
rmpcatch_layer(planner rmpcatch_rmp)
rmpcatch_layer(control rmpcatch_common)
rmpcatch_layer(perception rmpcatch_common)
rmpcatch_layer(estimation rmpcatch_common)

if(RMPCATCH_WITH_MUJOCO)
  find_package(mujoco 2.2.2 REQUIRED CONFIG)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  find_package(yaml-cpp REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(CLI11 REQUIRED)

  # Models and default configuration are compiled into the binary so that
  # `rmpcatch` runs from anywhere with no data files next to it.
  file(GLOB _models CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/models/*.xml)
  file(GLOB _configs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/*.yaml)
  # The HTML report's CSS and JS (assets/report/, inlined into its pages).
  file(GLOB _report_assets CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/report/*)
  rmpcatch_embed(rmpcatch_resources ${_models} ${_configs} ${_report_assets})

  rmpcatch_layer(sim rmpcatch_common mujoco::mujoco)
  target_link_libraries(rmpcatch_sim PUBLIC rmpcatch_resources)
  target_link_libraries(rmpcatch_resources PUBLIC rmpcatch_common)
  rmpcatch_layer(render rmpcatch_sim rmpcatch_perception Threads::Threads)
  # libOSMesa is opened at run time (dlopen) by the first OSMesa context
  # (src/render/osmesa_context.cpp), never linked: a process that does not render
  # (an analytic campaign and its workers) then never maps it and its LLVM, whose
  # relocation was ~15 % of a one-flight campaign's start-up (docs/PERFORMANCE.md).
  # Its soname (the target of the development symlink) and that symlink's path
  # are baked in; the soname is tried first.
  target_include_directories(rmpcatch_render PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_link_libraries(rmpcatch_render PRIVATE ${CMAKE_DL_LIBS})
  set(_osmesa_path "${pkgcfg_lib_OSMESA_OSMesa}")
  set(_osmesa_soname "libOSMesa.so.8")
  if(_osmesa_path AND IS_SYMLINK "${_osmesa_path}")
    file(READ_SYMLINK "${_osmesa_path}" _osmesa_link)
    get_filename_component(_osmesa_soname "${_osmesa_link}" NAME)
  endif()
  set_property(SOURCE ${PROJECT_SOURCE_DIR}/src/render/osmesa_context.cpp APPEND PROPERTY COMPILE_DEFINITIONS
               RMPCATCH_OSMESA_SONAME="${_osmesa_soname}" RMPCATCH_OSMESA_PATH="${_osmesa_path}")
  message(STATUS "rmpcatch: OSMesa opened at run time: ${_osmesa_soname} (else ${_osmesa_path})")
  # The EGL render backend (render.backend: egl | auto; src/render/gl_context.hpp)
  # is built when EGL's headers are found (Debian: libegl-dev). libEGL itself is
  # opened at run time (dlopen), never linked: linked, it would be global from
  # the start and MuJoCo would load its GL entry points from it even in a
  # process that renders with OSMesa. Without EGL, render.backend: egl is a
  # one-line error and auto takes OSMesa.
  option(RMPCATCH_EGL "Build the EGL render backend when EGL is found" ON)
  if(RMPCATCH_EGL)
    pkg_check_modules(EGL egl)
  endif()
  if(RMPCATCH_EGL AND EGL_FOUND)
    target_sources(rmpcatch_render PRIVATE ${PROJECT_SOURCE_DIR}/src/render/egl/egl_context.cpp)
    target_include_directories(rmpcatch_render PRIVATE ${EGL_INCLUDE_DIRS})
    target_link_libraries(rmpcatch_render PRIVATE ${CMAKE_DL_LIBS})
    message(STATUS "rmpcatch: EGL render backend: on")
  else()
    target_sources(rmpcatch_render PRIVATE ${PROJECT_SOURCE_DIR}/src/render/egl/no_egl.cpp)
    message(STATUS "rmpcatch: EGL render backend: off (no EGL found, or -DRMPCATCH_EGL=OFF)")
  endif()
  rmpcatch_layer(flight rmpcatch_planner rmpcatch_control rmpcatch_perception rmpcatch_estimation rmpcatch_sim rmpcatch_render)
  # The learned pilot reads its policy file (JSON; learned_pilot.cpp).
  target_link_libraries(rmpcatch_flight PRIVATE nlohmann_json::nlohmann_json)
  # config: the YAML configuration -> the flight's parameter structs (scenarios).
  # runner: one flight of a scenario into its results folder (summary.json,
  # log.csv, videos; atomic files and folder locks). campaign: grids of
  # flights (worker pool, results tables, statistics, summary.md, HTML report,
  # the launcher the CLI and Python share). Each links only the layers below it.
  rmpcatch_layer(config rmpcatch_flight yaml-cpp nlohmann_json::nlohmann_json)
  target_compile_definitions(rmpcatch_config PUBLIC
    RMPCATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RMPCATCH_PYTHON="/usr/bin/python3")
  rmpcatch_layer(runner rmpcatch_config)
  rmpcatch_layer(campaign rmpcatch_runner Threads::Threads)

  file(GLOB _app_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/app/*.cpp)
  add_executable(rmpcatch ${_app_srcs})
  target_link_libraries(rmpcatch PRIVATE rmpcatch_campaign CLI11::CLI11)

  if(RMPCATCH_PYTHON)
    # The package as Python imports it: build/python/rmpcatch/ holds the .py
    # files of python/rmpcatch/ (copied) and the extension _core, so
    # PYTHONPATH=build/python imports the build tree.
    set(RMPCATCH_PY_DIR ${PROJECT_BINARY_DIR}/python/rmpcatch)
    file(GLOB _py_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/rmpcatch/*.py)
    file(GLOB _pyext_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/python/*.cpp)
    pybind11_add_module(rmpcatch_python MODULE ${_pyext_srcs})
    target_link_libraries(rmpcatch_python PRIVATE rmpcatch_campaign)
    target_include_directories(rmpcatch_python PRIVATE ${PROJECT_SOURCE_DIR}/include)
    set_target_properties(rmpcatch_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${RMPCATCH_PY_DIR})
    set(_py_copies)
    foreach(_py ${_py_srcs})
      get_filename_component(_pyn ${_py} NAME)
      add_custom_command(OUTPUT ${RMPCATCH_PY_DIR}/${_pyn}
                         COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_py} ${RMPCATCH_PY_DIR}/${_pyn}
                         DEPENDS ${_py} COMMENT "python/rmpcatch/${_pyn}")
      list(APPEND _py_copies ${RMPCATCH_PY_DIR}/${_pyn})
    endforeach()
    add_custom_target(rmpcatch_python_files ALL DEPENDS ${_py_copies})
    add_dependencies(rmpcatch_python rmpcatch_python_files)

    # cmake --install: <prefix>/lib/python3.X/site-packages/rmpcatch (override
    # with -DRMPCATCH_PYTHON_INSTALL_DIR=...).
    if(NOT DEFINED RMPCATCH_PYTHON_INSTALL_DIR)
      execute_process(COMMAND ${Python3_EXECUTABLE} -c
                        "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', vars={'base': '', 'platbase': ''}).lstrip('/'))"
                      OUTPUT_VARIABLE _py_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
      set(RMPCATCH_PYTHON_INSTALL_DIR "${_py_platlib}" CACHE STRING "Install folder of the Python package, relative to the prefix")
    endif()
    install(TARGETS rmpcatch_python LIBRARY DESTINATION ${RMPCATCH_PYTHON_INSTALL_DIR}/rmpcatch)
    install(FILES ${_py_srcs} DESTINATION ${RMPCATCH_PYTHON_INSTALL_DIR}/rmpcatch)
  endif()
endif()

if(RMPCATCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # One test executable per layer: tests/<layer>/*.cpp.
  function(rmpcatch_tests layer)
    file(GLOB _tsrcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${layer}/*.cpp)
    if(_tsrcs)
      add_executable(test_${layer} ${_tsrcs} ${PROJECT_SOURCE_DIR}/tests/model_cache_off.cpp)
      target_link_libraries(test_${layer} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
      target_include_directories(test_${layer} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
      target_compile_definitions(test_${layer} PRIVATE RMPCATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
      gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 120
                           PROPERTIES LABELS ${layer})
    endif()
  endfunction()
  rmpcatch_tests(common rmpcatch_common)
  rmpcatch_tests(rmp rmpcatch_rmp)
  rmpcatch_tests(planner rmpcatch_planner)
  rmpcatch_tests(control rmpcatch_control)
  rmpcatch_tests(perception rmpcatch_perception)
  # The estimator's consistency tests feed it the project's own detector and
  # SPEC noise (perception), which the estimation layer itself does not use.
  rmpcatch_tests(estimation rmpcatch_estimation rmpcatch_perception)
  # No function in src/ over 80 lines (scripts/long_functions.py; README "Layout"),
  # (an allow-list, --allow NAME, is empty today).
  find_program(RMPCATCH_PYTHON3 NAMES python3 HINTS /usr/bin NO_DEFAULT_PATH)
  if(NOT RMPCATCH_PYTHON3)
    find_program(RMPCATCH_PYTHON3 NAMES python3)
  endif()
  if(RMPCATCH_PYTHON3)
    add_test(NAME long_functions
             COMMAND ${RMPCATCH_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/long_functions.py
                     ${PROJECT_SOURCE_DIR}/src)
    set_tests_properties(long_functions PROPERTIES LABELS layout)
  endif()
  if(RMPCATCH_WITH_MUJOCO)
    rmpcatch_tests(sim rmpcatch_sim rmpcatch_control)
    rmpcatch_tests(render rmpcatch_render)
    rmpcatch_tests(flight rmpcatch_flight)
    # Config tests also load campaign files and build flights from scenarios.
    rmpcatch_tests(config rmpcatch_campaign)
    rmpcatch_tests(runner rmpcatch_runner)
    rmpcatch_tests(campaign rmpcatch_campaign)
    rmpcatch_tests(app rmpcatch_campaign)
    if(RMPCATCH_PYTHON)
      # tests/python (pytest) against the build tree's package.
      add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python
               WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
      set_tests_properties(python PROPERTIES LABELS python TIMEOUT 600
        ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;RMPCATCH_EXE=$<TARGET_FILE:rmpcatch>;RMPCATCH_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
      add_test(NAME python_install
               COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${PROJECT_BINARY_DIR}/python-install-test
                       -DPYTHON=${Python3_EXECUTABLE} -DPKG_DIR=${RMPCATCH_PYTHON_INSTALL_DIR}
                       -P ${PROJECT_SOURCE_DIR}/cmake/test_python_install.cmake)
      set_tests_properties(python_install PROPERTIES LABELS python ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
    endif()
    # A test script run by Debian's python3 with the CLI and the source tree:
    # ctest NAME, LABEL, TIMEOUT in s; exit 77 is a skip.
    function(rmpcatch_script_test name script label timeout)
      add_test(NAME ${name}
               COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/${script} $<TARGET_FILE:rmpcatch> ${PROJECT_SOURCE_DIR})
      set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout} SKIP_RETURN_CODE 77)
    endfunction()
    # The HTML report in headless Chromium (tests/browser/; skipped, exit 77,
    # only when chromium is not installed: scripts/setup.sh installs it), and
    # the newcomer's walk (README): the default campaign command, the report's
    # worst cell, the link to a failed flight's replay and why it failed. Not in
    # the sanitizer build: their time is Chromium's, and the report writer they
    # drive is checked under the sanitizers by tests/campaign/test_replay.cpp.
    if(NOT RMPCATCH_SANITIZE)
      rmpcatch_script_test(browser_report tests/browser/test_report_browser.py browser 600)
      rmpcatch_script_test(browser_walk tests/browser/test_report_walk.py browser 600)
    endif()
    # render.backend: osmesa and egl fly a small rendered campaign grid to the
    # same rows and per-frame detections (tests/render_backends/). Skipped, exit
    # 77, only where no EGL context can be made.
    rmpcatch_script_test(render_backends tests/render_backends/test_backend_campaign.py render 300)
    # scripts/slurm/ without a cluster (arguments, SIGTERM mid-shard, resume,
    # lock), and a campaign on a private one-node Slurm cluster: sharded,
    # requeued, timed out, resumed and merged (tests/slurm/; scripts/slurm/;
    # skipped, exit 77, only where slurm-wlm and munge cannot be installed or
    # started). Not in the sanitizer build: they test the scripts and Slurm, and
    # the engine they drive (signals, resume, the folder's lock) is the one the
    # campaign and reliability tests (tests/app/) check under the sanitizers.
    if(NOT RMPCATCH_SANITIZE)
      rmpcatch_script_test(slurm_scripts tests/slurm/test_slurm_scripts.py slurm 300)
      rmpcatch_script_test(slurm_campaign tests/slurm/test_slurm_campaign.py slurm 900)
    endif()
    if(TARGET test_app)
      add_dependencies(test_app rmpcatch)
      target_compile_definitions(test_app PRIVATE RMPCATCH_EXE="$<TARGET_FILE:rmpcatch>")
    endif()
  endif()
  # No test writes into the user's compiled-model cache (~/.cache/rmpcatch; the
  # test executables turn it off themselves: tests/model_cache_off.cpp).
  get_property(_plain_tests DIRECTORY PROPERTY TESTS)
  if(_plain_tests)
    set_property(TEST ${_plain_tests} APPEND PROPERTY ENVIRONMENT "RMPCATCH_MODEL_CACHE=off")
  endif()
endif()

if(RMPCATCH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB _benches CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/bench_*.cpp)
  foreach(_b ${_benches})
    get_filename_component(_bn ${_b} NAME_WE)
    # bench_<layer>.cpp links the layer named after it (and everything below).
    string(REPLACE "bench_" "" _layer ${_bn})
    if(TARGET rmpcatch_${_layer} AND RMPCATCH_WITH_MUJOCO AND NOT _layer MATCHES "^(rmp|planner|control|perception|estimation|common)$")
      # MuJoCo layers' benchmarks also load scenarios and campaigns and fly them.
      add_executable(${_bn} ${_b})
      target_link_libraries(${_bn} PRIVATE rmpcatch_${_layer} rmpcatch_campaign benchmark::benchmark)
    elseif(TARGET rmpcatch_${_layer})
      add_executable(${_bn} ${_b})
      target_link_libraries(${_bn} PRIVATE rmpcatch_${_layer} benchmark::benchmark)
    elseif(RMPCATCH_WITH_MUJOCO)
      add_executable(${_bn} ${_b})
      target_link_libraries(${_bn} PRIVATE rmpcatch_campaign benchmark::benchmark)
    endif()
  endforeach()
endif()
