cmake_minimum_required(VERSION 3.25)
project(flatslide VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Warnings are errors in our own code only (flatslide_warnings is linked by
# every target we write; system headers stay outside it).
add_library(flatslide_warnings INTERFACE)
option(FLATSLIDE_WERROR "warnings are errors (off for compilers the code is not kept clean for)" ON)
target_compile_options(flatslide_warnings INTERFACE -Wall -Wextra $<$<BOOL:${FLATSLIDE_WERROR}>:-Werror>)
# The libFuzzer harnesses (fuzz/), for a clang build with sanitizers:
# deploy/fuzz.sh configures build-fuzz/ with it on.
option(FLATSLIDE_FUZZ "build the fuzz harnesses (clang)" OFF)

find_package(mujoco 2.2 REQUIRED)
# Debian's mujoco target names /usr/include/libqhull_r/ as an include
# directory; it exists only with libqhull-dev. Keep just the real one.
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "/usr/include")
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco videoio)
find_package(yaml-cpp REQUIRED)
find_package(GTest REQUIRED)

enable_testing()
include(GoogleTest)

# flatslide_test(NAME SOURCES... LIBS ... [LABELS ...]): one gtest binary.
function(flatslide_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS;PROPERTIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main flatslide_warnings)
  target_compile_definitions(${name} PRIVATE FLATSLIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(T_LABELS)
    gtest_discover_tests(${name} TEST_PREFIX "${name}." PROPERTIES LABELS "${T_LABELS}"
                         ${T_PROPERTIES} DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${name} TEST_PREFIX "${name}." PROPERTIES LABELS "unit"
                         DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# flatslide_help_test(TARGET): the program answers --help with status 0.
function(flatslide_help_test target)
  add_test(NAME ${target}.help COMMAND ${target} --help)
  set_tests_properties(${target}.help PROPERTIES LABELS "unit")
endfunction()

# flatslide_bad_flag_test(TARGET FLAG VALUE): the program refuses FLAG VALUE
# with status 2 and a message naming the flag and the value.
function(flatslide_bad_flag_test target flag value)
  string(REGEX REPLACE "^-+" "" short ${flag})
  set(name ${target}.bad_${short})
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${target}> -DNAME=${target}
                   -DFLAG=${flag} -DVALUE=${value}
                   -P ${PROJECT_SOURCE_DIR}/cmake/bad_flag_test.cmake)
  set_tests_properties(${name} PROPERTIES LABELS "unit")
endfunction()

# Components, in dependency order. A folder is added once it exists.
# FLATSLIDE_ONLY (a list of folders) builds a subset, for work in progress.
set(FLATSLIDE_ONLY "" CACHE STRING "build only these component folders")
set(components
    idl common/geometry common/cli common/fsutil common/scene common/config common/task common/sim
    common/masks common/nn common/env common/scenegen common/render common/camera common/expert
    common/replay common/recorder common/algo common/trainer common/curriculum common/protocol common/transport
    common/weights common/process actor replay learner evaluator cluster robot_bridge tools bench)
if(FLATSLIDE_ONLY)
  set(components ${FLATSLIDE_ONLY})
endif()
foreach(dir ${components})
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(FLATSLIDE_FUZZ)
  add_subdirectory(fuzz)
endif()

# Tests mirror the components: tests/<component>/CMakeLists.txt.
file(GLOB test_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/tests/*)
foreach(dir ${test_dirs})
  get_filename_component(name ${dir} NAME)
  if(FLATSLIDE_ONLY AND NOT "common/${name}" IN_LIST FLATSLIDE_ONLY AND NOT name IN_LIST FLATSLIDE_ONLY)
    continue()
  endif()
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
