cmake_minimum_required(VERSION 3.22)
project(salient VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SALIENT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SALIENT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs freetype)
find_package(octomap REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_path(DXFLIB_INCLUDE_DIR dl_dxf.h PATH_SUFFIXES dxflib REQUIRED)
find_library(DXFLIB_LIBRARY dxflib REQUIRED)

set(SALIENT_WARNINGS -Wall -Wextra -Werror)
set(SALIENT_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder beside the checkout")

# One static library per module: src/<m>/*.cc, headers in include/salient/<m>/.
# Tests: tests/<m>/*_test.cc -> test_<m>; benchmarks: tests/<m>/*_bench.cc -> bench_<m>.
set(SALIENT_MODULES "")
function(salient_module name)
  cmake_parse_arguments(M "" "" "DEPS;LIBS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/src/${name}/*.cc")
  if(srcs)
    add_library(salient_${name} STATIC ${srcs})
    target_include_directories(salient_${name} PUBLIC "${CMAKE_SOURCE_DIR}/include")
    target_compile_options(salient_${name} PRIVATE ${SALIENT_WARNINGS})
    target_link_libraries(salient_${name} PUBLIC ${M_DEPS} ${M_LIBS})
  else()
    add_library(salient_${name} INTERFACE)
    target_include_directories(salient_${name} INTERFACE "${CMAKE_SOURCE_DIR}/include")
    target_link_libraries(salient_${name} INTERFACE ${M_DEPS} ${M_LIBS})
  endif()
  set(SALIENT_MODULES ${SALIENT_MODULES} salient_${name} PARENT_SCOPE)
endfunction()

set(OCTOMAP_TARGETS ${OCTOMAP_LIBRARIES})
salient_module(geometry LIBS Eigen3::Eigen)
salient_module(sensors  DEPS salient_geometry)
salient_module(io       DEPS salient_geometry salient_sensors LIBS nlohmann_json::nlohmann_json yaml-cpp)
salient_module(world    DEPS salient_geometry salient_sensors salient_io LIBS yaml-cpp ${OpenCV_LIBS} ${DXFLIB_LIBRARY})
salient_module(sim      DEPS salient_world salient_sensors salient_io)
salient_module(viz      DEPS salient_world LIBS ${OpenCV_LIBS})
salient_module(features DEPS salient_sensors salient_io)
salient_module(slam     DEPS salient_features salient_io)
salient_module(mapping  DEPS salient_world salient_slam LIBS ${OCTOMAP_LIBRARIES} ${OpenCV_LIBS})
salient_module(planning DEPS salient_mapping salient_sim)
salient_module(report   DEPS salient_planning salient_viz LIBS ${OpenCV_LIBS})
salient_module(batch    DEPS salient_report Threads::Threads)
if(TARGET salient_world)
  target_include_directories(salient_world SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS} ${DXFLIB_INCLUDE_DIR})
endif()
target_include_directories(salient_mapping SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS})
target_compile_definitions(salient_geometry INTERFACE SALIENT_VERSION="${PROJECT_VERSION}")
# Circling's SIMD paths repeat the scalar double arithmetic lane by lane and
# must give the same bits: no multiply-add contraction there, whatever the
# compiler's default (GCC contracts inside its AVX-512 functions, clang
# within expressions).
set_source_files_properties("${CMAKE_SOURCE_DIR}/src/features/circling.cc" PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off")

# The aggregate library every consumer links.
add_library(salient_all INTERFACE)
target_link_libraries(salient_all INTERFACE ${SALIENT_MODULES})

# The CLI binary `salient`.
file(GLOB tool_srcs CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tools/*.cc")
add_executable(salient_cli ${tool_srcs})
set_target_properties(salient_cli PROPERTIES OUTPUT_NAME salient RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
target_compile_options(salient_cli PRIVATE ${SALIENT_WARNINGS})
target_link_libraries(salient_cli PRIVATE salient_all CLI11::CLI11)
target_compile_definitions(salient_cli PRIVATE SALIENT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

if(SALIENT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  foreach(mod ${SALIENT_MODULES})
    string(REPLACE "salient_" "" m ${mod})
    file(GLOB tsrcs CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tests/${m}/*_test.cc")
    if(tsrcs)
      add_executable(test_${m} ${tsrcs})
      target_compile_options(test_${m} PRIVATE ${SALIENT_WARNINGS})
      target_link_libraries(test_${m} PRIVATE salient_all GTest::gtest GTest::gtest_main GTest::gmock)
      target_include_directories(test_${m} PRIVATE "${CMAKE_SOURCE_DIR}")  # tests/testing/*.h
      target_compile_definitions(test_${m} PRIVATE
        SALIENT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SALIENT_SHARED_DIR="${SALIENT_SHARED_DIR}"
        SALIENT_CLI="$<TARGET_FILE:salient_cli>")
      gtest_discover_tests(test_${m} WORKING_DIRECTORY "${CMAKE_BINARY_DIR}" DISCOVERY_TIMEOUT 60)
    endif()
  endforeach()
endif()

if(SALIENT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  foreach(mod ${SALIENT_MODULES})
    string(REPLACE "salient_" "" m ${mod})
    file(GLOB bsrcs CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tests/${m}/*_bench.cc")
    if(bsrcs)
      add_executable(bench_${m} ${bsrcs})
      target_compile_options(bench_${m} PRIVATE ${SALIENT_WARNINGS})
      target_link_libraries(bench_${m} PRIVATE salient_all benchmark::benchmark benchmark::benchmark_main)
      target_include_directories(bench_${m} PRIVATE "${CMAKE_SOURCE_DIR}")  # tests/testing/*.h
      target_compile_definitions(bench_${m} PRIVATE
        SALIENT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SALIENT_SHARED_DIR="${SALIENT_SHARED_DIR}")
    endif()
  endforeach()
endif()

# ---- BEGIN fuzz targets (helper "hardening"; see tools/fuzz.sh) -------------
# libFuzzer targets: each tests/fuzz/<name>_fuzz.cc becomes fuzz_<name>,
# linked with -fsanitize=fuzzer. Configure with clang and instrumented flags,
# as tools/fuzz.sh does:
#   CXX=clang++ cmake -S . -B build-fuzz -DSALIENT_BUILD_FUZZERS=ON \
#     -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined ..."
option(SALIENT_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if(SALIENT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SALIENT_BUILD_FUZZERS needs clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # clang warns about things GCC does not: report them, do not fail the fuzz build.
  foreach(mod ${SALIENT_MODULES})
    get_target_property(mod_type ${mod} TYPE)
    if(NOT mod_type STREQUAL "INTERFACE_LIBRARY")
      target_compile_options(${mod} PRIVATE -Wno-error)
    endif()
  endforeach()
  file(GLOB fuzz_srcs CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tests/fuzz/*_fuzz.cc")
  foreach(src ${fuzz_srcs})
    get_filename_component(fname ${src} NAME_WE)
    string(REGEX REPLACE "_fuzz$" "" fname ${fname})
    add_executable(fuzz_${fname} ${src})
    target_compile_options(fuzz_${fname} PRIVATE ${SALIENT_WARNINGS} -fsanitize=fuzzer)
    target_link_options(fuzz_${fname} PRIVATE -fsanitize=fuzzer)
    # A "// fuzz-links: salient_<module>" line in the source names the one
    # library the target needs (fewer libraries to instrument); default all.
    file(STRINGS ${src} fuzz_links REGEX "^// fuzz-links: ")
    if(fuzz_links)
      string(REGEX REPLACE "^// fuzz-links: *" "" fuzz_links "${fuzz_links}")
      separate_arguments(fuzz_links)
    else()
      set(fuzz_links salient_all)
    endif()
    target_link_libraries(fuzz_${fname} PRIVATE ${fuzz_links})
  endforeach()
endif()
# ---- END fuzz targets --------------------------------------------------------
