cmake_minimum_required(VERSION 3.25)
project(shipsim VERSION 0.1.0 LANGUAGES CXX)

# ---- options -------------------------------------------------------------------------------------------------
option(SHIPSIM_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(SHIPSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHIPSIM_TSAN "Build with ThreadSanitizer (-O1 -g; the threads tests: ctest -L threads)" OFF)
option(SHIPSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SHIPSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# tests/fuzz: only the libFuzzer targets and the libraries they need, with ASan + UBSan (clang 16: CC=clang-16
# CXX=clang++-16 in a build directory of their own; tools/fuzz does it). docs/fuzzing.md.
option(SHIPSIM_FUZZ "Build only the libFuzzer targets (tests/fuzz), with clang" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra -Wpedantic)
if(SHIPSIM_WERROR)
  add_compile_options(-Werror)
endif()
if(SHIPSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SHIPSIM_TSAN)
  if(SHIPSIM_SANITIZE)
    message(FATAL_ERROR "SHIPSIM_TSAN and SHIPSIM_SANITIZE are mutually exclusive (TSan cannot run with ASan)")
  endif()
  # -O1 after the build type's flags, so that it wins over RelWithDebInfo's -O2 or Debug's -O0
  add_compile_options(-fsanitize=thread -O1 -g -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

if(SHIPSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR CMAKE_CXX_COMPILER_VERSION VERSION_LESS 16)
    message(FATAL_ERROR "SHIPSIM_FUZZ needs clang >= 16 (libFuzzer; CC=clang-16 CXX=clang++-16), "
                        "not ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
  endif()
  if(SHIPSIM_SANITIZE OR SHIPSIM_TSAN)
    message(FATAL_ERROR "SHIPSIM_FUZZ brings its own sanitizers: leave SHIPSIM_SANITIZE and SHIPSIM_TSAN off")
  endif()
  set(SHIPSIM_BUILD_TESTS OFF)
  set(SHIPSIM_BUILD_BENCHMARKS OFF)
  # Every object gets libFuzzer's coverage instrumentation (fuzzer-no-link; the targets link -fsanitize=fuzzer,
  # tests/fuzz/CMakeLists.txt), ASan and UBSan (any report aborts), libstdc++'s bounds assertions, -O1 -g after the
  # build type's flags so that they win.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -O1 -g -D_GLIBCXX_ASSERTIONS)
  add_link_options(-fsanitize=address,undefined)
  # libstdc++ 12 offers <expected> only when __cpp_concepts >= 202002L (it needs P0848, conditionally trivial
  # special members). clang 16 implements P0848 but still reports 201907L (clang 14 implements neither, so no
  # clang 14 build of this tree: docs/fuzzing.md). Say what clang 16 does; undefined first, so no redefinition.
  add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:-U__cpp_concepts;-D__cpp_concepts=202002L>")
endif()

# ---- dependencies (all Debian 12 packages; tools/setup installs them) ------------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(BLAS REQUIRED)   # libopenblas-dev provides the BLAS alternative
find_library(LAPACKE_LIBRARY NAMES lapacke REQUIRED)
find_path(LAPACKE_INCLUDE_DIR NAMES lapacke.h REQUIRED)

# SuiteSparse 5.12 in Debian ships no CMake config: find it by hand.
find_path(SUITESPARSE_INCLUDE_DIR NAMES cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY NAMES cholmod REQUIRED)
find_library(UMFPACK_LIBRARY NAMES umfpack REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY NAMES suitesparseconfig REQUIRED)
add_library(shipsim_suitesparse INTERFACE)
target_include_directories(shipsim_suitesparse SYSTEM INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(shipsim_suitesparse INTERFACE ${CHOLMOD_LIBRARY} ${UMFPACK_LIBRARY}
                      ${SUITESPARSECONFIG_LIBRARY})
add_library(SuiteSparse::SuiteSparse ALIAS shipsim_suitesparse)

# Eigen on OpenBLAS/LAPACKE for the panel solver (shipsim_panel only): dense products and LU go to the optimised
# kernels (about 2x faster here). Everything else uses Eigen's fixed-size, header-only part and links no BLAS.
add_library(shipsim_eigen_blas INTERFACE)
target_link_libraries(shipsim_eigen_blas INTERFACE Eigen3::Eigen ${BLAS_LIBRARIES} ${LAPACKE_LIBRARY})
target_include_directories(shipsim_eigen_blas SYSTEM INTERFACE ${LAPACKE_INCLUDE_DIR})
target_compile_definitions(shipsim_eigen_blas INTERFACE EIGEN_USE_BLAS EIGEN_USE_LAPACKE)

find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

# ---- modules: the links mirror the one-way dependency rule (docs/ARCHITECTURE.md) -----------------------------
add_subdirectory(rt_core)   # shipsim_rt_core (std, Eigen), shipsim_analysis, shipsim_panel (+ BLAS, SuiteSparse)
add_subdirectory(io)        # -> rt_core
add_subdirectory(bridge)    # -> rt_core
add_subdirectory(config)    # -> rt_core (the only yaml-cpp user)
# The checkout's path for the tests, benchmarks and fuzz targets (tests/support/source_dir.h), in this one object only,
# so that no other object's compile line names the clone and ccache shares them between clones (tools/build)
if(SHIPSIM_BUILD_TESTS OR SHIPSIM_BUILD_BENCHMARKS OR SHIPSIM_FUZZ)
  add_library(shipsim_source_dir STATIC tests/support/source_dir.cc)
  target_compile_definitions(shipsim_source_dir PRIVATE SHIPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(shipsim_source_dir PUBLIC ${PROJECT_SOURCE_DIR})
endif()
if(SHIPSIM_FUZZ)
  add_subdirectory(tests/fuzz)  # -> io, config, bridge (no tools: nothing of the executable is fuzzed)
else()
  add_subdirectory(tools)     # -> everything
endif()

if(SHIPSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SHIPSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Targets that `all` leaves out (they stay buildable by name): .ci/run's ASan pass names the executables of the tests
# it does not run, whose discovered tests then show up as <target>_NOT_BUILT and are excluded with them.
set(SHIPSIM_EXCLUDE_FROM_ALL "" CACHE STRING "Targets the default build skips (a ;-list; .ci/run's ASan pass)")
foreach(t IN LISTS SHIPSIM_EXCLUDE_FROM_ALL)
  if(NOT TARGET ${t})
    message(FATAL_ERROR "SHIPSIM_EXCLUDE_FROM_ALL: no target ${t}")
  endif()
  set_target_properties(${t} PROPERTIES EXCLUDE_FROM_ALL ON)
endforeach()
