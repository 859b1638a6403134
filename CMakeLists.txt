cmake_minimum_required(VERSION 3.18)
project(dragon VERSION 0.1.0 LANGUAGES C CXX)

# C11 for libdragon and the `dragon` command, C++17 for the verifier and tests.
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(DRAGON_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DRAGON_VERIFY "Build dragon-verify (needs CGAL, GMP, MPFR, Arb)" ON)
option(DRAGON_TESTS "Build the Boost.Test suites" ON)

# No -ffast-math anywhere: the solver relies on IEEE semantics.
set(DRAGON_WARN_C -Wall -Wextra -Wshadow -Wpedantic -Wno-unused-parameter)
set(DRAGON_WARN_CXX -Wall -Wextra -Wno-unused-parameter)
if(DRAGON_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET jansson)
pkg_check_modules(XLSX REQUIRED IMPORTED_TARGET xlsxwriter)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_library(M_LIB m)

# ---- libdragon -----------------------------------------------------------
add_library(dragon_lib
  src/status.c src/model.c src/spiral.c src/chain.c src/geom.c
  src/collide.c src/pitch.c src/casefile.c src/xlsx.c src/uturn.c src/draw.c src/output.c)
add_library(dragon::dragon ALIAS dragon_lib)
add_compile_definitions(DRAGON_VERSION="${PROJECT_VERSION}")
set_target_properties(dragon_lib PROPERTIES OUTPUT_NAME dragon)
target_include_directories(dragon_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(dragon_lib PRIVATE ${DRAGON_WARN_C})
target_link_libraries(dragon_lib PUBLIC PkgConfig::JANSSON PkgConfig::XLSX PkgConfig::CAIRO ${M_LIB})

add_executable(dragon src/main.c src/cli.c src/cli_common.c src/cli_uturn.c src/cli_draw.c)
target_compile_options(dragon PRIVATE ${DRAGON_WARN_C})
target_link_libraries(dragon PRIVATE dragon::dragon)

# ---- dragon-verify -------------------------------------------------------
if(DRAGON_VERIFY)
  find_package(CGAL REQUIRED)
  find_path(ARB_INCLUDE_DIR arb.h REQUIRED)
  find_library(ARB_LIB NAMES flint-arb arb REQUIRED)
  find_library(FLINT_LIB flint REQUIRED)
  find_library(MPFR_LIB mpfr REQUIRED)
  find_library(GMP_LIB gmp REQUIRED)
  find_library(GMPXX_LIB gmpxx REQUIRED)
  find_package(Threads REQUIRED)
  # The verifier core is a library so that the tests can reach it; only
  # verify/exact.cpp includes CGAL headers (each CGAL TU costs ~30 s).
  add_library(dragon_verify_core STATIC
    verify/decimal.cpp verify/ball.cpp verify/exact.cpp verify/boxes.cpp verify/uturn.cpp
    verify/claims.cpp verify/claims_common.cpp verify/claims_state.cpp verify/claims_collision.cpp
    verify/claims_pitch.cpp verify/claims_uturn.cpp)
  target_include_directories(dragon_verify_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/verify ${ARB_INCLUDE_DIR})
  target_compile_options(dragon_verify_core PRIVATE ${DRAGON_WARN_CXX})
  target_link_libraries(dragon_verify_core PUBLIC dragon::dragon CGAL::CGAL ${ARB_LIB} ${FLINT_LIB} ${MPFR_LIB} ${GMPXX_LIB} ${GMP_LIB} Threads::Threads)
  add_executable(dragon-verify verify/main.cpp)
  target_compile_options(dragon-verify PRIVATE ${DRAGON_WARN_CXX})
  target_link_libraries(dragon-verify PRIVATE dragon_verify_core)
endif()

# ---- benchmarks (not tests) ---------------------------------------------
add_executable(dragon-bench bench/bench.c)
target_link_libraries(dragon-bench PRIVATE dragon::dragon)

# ---- tests -------------------------------------------------------------------
if(DRAGON_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DRAGON_VERIFY)
  add_executable(dragon-verify-bench bench/bench_verify.cpp)
  target_link_libraries(dragon-verify-bench PRIVATE dragon_verify_core)
endif()
