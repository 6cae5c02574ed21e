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
option(RMPCATCH_WITH_MUJOCO "Build the MuJoCo-based layers (sim, render, experiments, app)" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(RMPCATCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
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
  "experiments:flight,planner,control,perception,estimation,sim,render,rmp,common"
  "app:experiments,flight,planner,control,perception,estimation,sim,render,rmp,common")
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
  find_package(Python3 COMPONENTS Interpreter)

  # Models and default configuration are compiled into the binary so that
  # `rmpcatch` runs from anywhere with no data files next to it.
  file(GLOB _models CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/models/*.xml)
  file(GLOB _configs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/*.yaml)
  rmpcatch_embed(rmpcatch_resources ${_models} ${_configs})

  rmpcatch_layer(sim rmpcatch_common mujoco::mujoco)
  target_link_libraries(rmpcatch_sim PUBLIC rmpcatch_resources)
  target_link_libraries(rmpcatch_resources PUBLIC rmpcatch_common)
  rmpcatch_layer(render rmpcatch_sim rmpcatch_perception PkgConfig::OSMESA Threads::Threads)
  rmpcatch_layer(flight rmpcatch_planner rmpcatch_control rmpcatch_perception rmpcatch_estimation rmpcatch_sim rmpcatch_render)
  rmpcatch_layer(experiments rmpcatch_flight yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
  target_compile_definitions(rmpcatch_experiments PUBLIC
    RMPCATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RMPCATCH_PYTHON="/usr/bin/python3")

  file(GLOB _app_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/app/*.cpp)
  add_executable(rmpcatch ${_app_srcs})
  target_link_libraries(rmpcatch PRIVATE rmpcatch_experiments CLI11::CLI11)
endif()

if(RMPCATCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # One test executable per layer: tests/<layer>/*.cpp.
  function(rmpcatch_tests layer)
    file(GLOB _tsrcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${layer}/*.cpp)
    if(_tsrcs)
      add_executable(test_${layer} ${_tsrcs})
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
  if(RMPCATCH_WITH_MUJOCO)
    rmpcatch_tests(sim rmpcatch_sim rmpcatch_control)
    rmpcatch_tests(render rmpcatch_render)
    rmpcatch_tests(flight rmpcatch_flight)
    rmpcatch_tests(experiments rmpcatch_experiments)
    rmpcatch_tests(app rmpcatch_experiments)
    if(TARGET test_app)
      add_dependencies(test_app rmpcatch)
      target_compile_definitions(test_app PRIVATE RMPCATCH_EXE="$<TARGET_FILE:rmpcatch>")
    endif()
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
      # MuJoCo layers' benchmarks also load scenarios (experiments).
      add_executable(${_bn} ${_b})
      target_link_libraries(${_bn} PRIVATE rmpcatch_${_layer} rmpcatch_experiments benchmark::benchmark)
    elseif(TARGET rmpcatch_${_layer})
      add_executable(${_bn} ${_b})
      target_link_libraries(${_bn} PRIVATE rmpcatch_${_layer} benchmark::benchmark)
    elseif(RMPCATCH_WITH_MUJOCO)
      add_executable(${_bn} ${_b})
      target_link_libraries(${_bn} PRIVATE rmpcatch_experiments benchmark::benchmark)
    endif()
  endforeach()
endif()
