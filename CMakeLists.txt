# autorot: pilot-in-the-loop simulator of helicopter power failure (Okuno et al. 1991).
cmake_minimum_required(VERSION 3.20)
project(autorot VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(AUTOROT_WERROR   "Treat warnings as errors (CI)" OFF)
set(AUTOROT_SANITIZE OFF CACHE STRING
    "OFF; ON or address: AddressSanitizer and UndefinedBehaviorSanitizer; thread: ThreadSanitizer")
option(AUTOROT_TESTS    "Build the tests" ON)
option(AUTOROT_BENCH    "Build the benchmarks" ON)
option(AUTOROT_FUZZ     "Build only the parsers of outside input and their libFuzzer targets (clang; tests/fuzz)" OFF)

include(cmake/autorot.cmake)
include(GNUInstallDirs)

find_package(PkgConfig REQUIRED)

# The version with its commit (sim/base/version.h), rewritten at every build only when it
# changes (cmake/version.cmake).
set(AUTOROT_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
add_custom_target(autorot_version_header
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}
          -DOUT=${AUTOROT_GENERATED_DIR}/autorot_version_gen.h -DVERSION=${PROJECT_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${AUTOROT_GENERATED_DIR}/autorot_version_gen.h
  VERBATIM)

# The fuzz build is its own tree: the parsers' sources only, compiled by clang with libFuzzer,
# ASan and UBSan (tests/fuzz/CMakeLists.txt), without the physics and its GCC-only flags.
if(AUTOROT_FUZZ)
  pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET jansson)
  pkg_check_modules(SDL2    REQUIRED IMPORTED_TARGET sdl2) # key and axis names of input/
  find_library(MATH_LIB m REQUIRED)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()
pkg_check_modules(ODE     REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET jansson)
pkg_check_modules(IPOPT   REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(LAPACK  REQUIRED IMPORTED_TARGET lapack) # dsyev for the convexified Hessian blocks
pkg_check_modules(CAIRO   REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(OSMESA  REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(PNG     REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET libdeflate) # the PNG writer's compression
pkg_check_modules(ISAL    REQUIRED IMPORTED_TARGET libisal)    # its default compressor
pkg_check_modules(SDL2    REQUIRED IMPORTED_TARGET sdl2)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3) # the logbook
find_library(MATH_LIB m REQUIRED)

# Dependencies point inward: app -> render, input, audio, logbook -> sim.
add_subdirectory(sim)
add_subdirectory(input)
add_subdirectory(audio)
add_subdirectory(render)
add_subdirectory(logbook)
add_subdirectory(app)
include(cmake/install.cmake)

if(AUTOROT_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AUTOROT_BENCH)
  add_subdirectory(bench)
endif()
