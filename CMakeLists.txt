cmake_minimum_required(VERSION 3.18)
project(dragon VERSION 0.2.0 LANGUAGES C CXX)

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
  # line tables are all a sanitizer's report needs: -g1 instead of -g cuts the
  # instrumented CGAL and Arb translation units' compile time by a third
  string(REPLACE "-g" "-g1" CMAKE_C_FLAGS_RELWITHDEBINFO "${CMAKE_C_FLAGS_RELWITHDEBINFO}")
  string(REPLACE "-g" "-g1" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")
endif()

find_package(PkgConfig REQUIRED)
# the core's C11 threads (dragon_pitch_min's scan); in libc from glibc 2.34, in
# libpthread before
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)
pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET jansson)
pkg_check_modules(XLSX REQUIRED IMPORTED_TARGET xlsxwriter)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# ---- libdragon -----------------------------------------------------------
# The kinematics core (C11, libm and C11 threads only) and the I/O modules (case files,
# workbooks, pictures, output files: jansson, libxlsxwriter, cairo) are
# compiled apart, so the core links without the I/O libraries (dragon_core,
# checked by tests/core_only.c). libdragon is both: static for the commands
# and the tests, shared (and static) when installed.
include(GNUInstallDirs)
# dragon/version.h: DRAGON_VERSION_STRING and friends, generated into the build tree
configure_file(scripts/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/dragon/version.h @ONLY)
# src/core: the kinematics (C11, libm and C11 threads only); src/io: files, pictures, the viewer's
# page; src/cli: the dragon command
set(DRAGON_CORE_SOURCES src/core/status.c src/core/model.c src/core/spiral.c src/core/chain.c src/core/geom.c
    src/core/collide.c src/core/pitch.c src/core/uturn.c src/core/path.c src/core/par.c)
# the viewer's page, embedded as a C string at build time
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/view_html.c
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/src/io/view.html -DOUT=${CMAKE_CURRENT_BINARY_DIR}/view_html.c
          -DNAME=dragon_view_html -P ${CMAKE_CURRENT_SOURCE_DIR}/scripts/embed.cmake
  DEPENDS src/io/view.html scripts/embed.cmake VERBATIM)
set(DRAGON_IO_SOURCES src/io/casefile.c src/io/xlsx.c src/io/draw.c src/io/output.c src/io/view.c ${CMAKE_CURRENT_BINARY_DIR}/view_html.c)
set(DRAGON_INCLUDE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# the step control's pre-filter and its batch of pairs (collide.c) are loops of plain
# double arithmetic that GCC's -O2 leaves scalar under its "very cheap" cost model;
# vector code computes the same numbers (no reassociation without -ffast-math, no
# contraction to FMA: -ffp-contract=off). The batch computes both sides of each select
# (-fno-trapping-math lets GCC if-convert; no value changes, and no code here reads the
# floating-point flags), its square roots inline (-fno-math-errno: the same correctly
# rounded sqrt), and reads a dozen arrays (more alias checks than GCC's default 10).
set_source_files_properties(src/core/collide.c PROPERTIES COMPILE_OPTIONS "$<$<C_COMPILER_ID:GNU>:-fvect-cost-model=cheap;-fno-math-errno;-fno-trapping-math;-ffp-contract=off;--param=vect-max-version-for-alias-checks=100>")
add_library(dragon_core_obj OBJECT ${DRAGON_CORE_SOURCES})
add_library(dragon_io_obj OBJECT ${DRAGON_IO_SOURCES})
foreach(t dragon_core_obj dragon_io_obj)
  set_target_properties(${t} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${t} PUBLIC ${DRAGON_INCLUDE})
  target_compile_options(${t} PRIVATE ${DRAGON_WARN_C})
endforeach()
target_link_libraries(dragon_io_obj PRIVATE PkgConfig::JANSSON PkgConfig::XLSX PkgConfig::CAIRO)
target_link_libraries(dragon_core_obj PRIVATE Threads::Threads)  # its compile flags (-pthread)
target_include_directories(dragon_io_obj PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/core)  # why.h, internal to libdragon

# libm by name, never by an absolute path: the exported CMake package must work on
# any machine (the linker finds libm where the system keeps it)
add_library(dragon_core STATIC $<TARGET_OBJECTS:dragon_core_obj>)
target_include_directories(dragon_core PUBLIC ${DRAGON_INCLUDE})
target_link_libraries(dragon_core PUBLIC m Threads::Threads)

add_library(dragon_lib STATIC $<TARGET_OBJECTS:dragon_core_obj> $<TARGET_OBJECTS:dragon_io_obj>)
add_library(dragon::dragon ALIAS dragon_lib)
set_target_properties(dragon_lib PROPERTIES OUTPUT_NAME dragon EXPORT_NAME dragon_static)
target_include_directories(dragon_lib PUBLIC ${DRAGON_INCLUDE})
# in the build tree the pkg-config targets; installed, the libraries by name (the
# consumer's linker finds them; libdragon-dev depends on their -dev packages)
target_link_libraries(dragon_lib PUBLIC
  $<BUILD_INTERFACE:PkgConfig::JANSSON> $<BUILD_INTERFACE:PkgConfig::XLSX> $<BUILD_INTERFACE:PkgConfig::CAIRO>
  $<INSTALL_INTERFACE:jansson> $<INSTALL_INTERFACE:xlsxwriter> $<INSTALL_INTERFACE:cairo> m Threads::Threads)

add_library(dragon_shared SHARED $<TARGET_OBJECTS:dragon_core_obj> $<TARGET_OBJECTS:dragon_io_obj>)
set_target_properties(dragon_shared PROPERTIES OUTPUT_NAME dragon EXPORT_NAME dragon
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(dragon_shared PUBLIC ${DRAGON_INCLUDE})
# the headers use none of the I/O libraries' types: they stay private to the .so
target_link_libraries(dragon_shared PRIVATE PkgConfig::JANSSON PkgConfig::XLSX PkgConfig::CAIRO PUBLIC m Threads::Threads)

add_executable(dragon src/cli/main.c src/cli/cli.c src/cli/cli_common.c src/cli/cli_uturn.c src/cli/cli_draw.c src/cli/cli_view.c)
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
  pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
  pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
  # The verifier core is a library so that the tests can reach it; only
  # verify/exact.cpp includes CGAL headers (each CGAL TU costs ~30 s).
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_html.c
    COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/verify/report.html -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report_html.c
            -DNAME=dragon_report_html -P ${CMAKE_CURRENT_SOURCE_DIR}/scripts/embed.cmake
    DEPENDS verify/report.html scripts/embed.cmake VERBATIM)
  add_library(dragon_verify_core STATIC ${CMAKE_CURRENT_BINARY_DIR}/report_html.c
    verify/decimal.cpp verify/progress.cpp verify/ball.cpp verify/fast.cpp verify/exact.cpp verify/boxes.cpp verify/path.cpp verify/links.cpp verify/cover.cpp
    verify/claims.cpp verify/claims_common.cpp verify/claims_state.cpp verify/claims_collision.cpp
    verify/claims_pitch.cpp verify/claims_path.cpp verify/workbook.cpp verify/workbook_check.cpp verify/pitch_jet.cpp verify/tangency.cpp verify/reuse.cpp verify/audit.cpp
    verify/atlas.cpp verify/atlas_draw.cpp verify/certificate.cpp)
  target_include_directories(dragon_verify_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/verify ${ARB_INCLUDE_DIR})
  target_compile_options(dragon_verify_core PRIVATE ${DRAGON_WARN_CXX})
  target_link_libraries(dragon_verify_core PUBLIC dragon::dragon CGAL::CGAL ${ARB_LIB} ${FLINT_LIB} ${MPFR_LIB} ${GMPXX_LIB} ${GMP_LIB} Threads::Threads
    PkgConfig::LIBZIP PkgConfig::LIBXML2 PkgConfig::JANSSON PkgConfig::CAIRO)
  add_executable(dragon-verify verify/main.cpp)
  target_compile_options(dragon-verify PRIVATE ${DRAGON_WARN_CXX})
  target_link_libraries(dragon-verify PRIVATE dragon_verify_core)
  # the independent checker: C11 on MPFI (intervals over MPFR) and libdragon's case
  # loader; nothing of verify/ (check/check.h)
  find_path(MPFI_INCLUDE_DIR mpfi.h REQUIRED)
  find_library(MPFI_LIB mpfi REQUIRED)
  # (its chain is also linked by tests/test_check_chain.cpp, the property tests of its enclosures)
  add_library(dragon_check_core STATIC check/state.c check/collision.c check/sweep.c check/safety.c check/pitch.c check/uturn.c check/path.c)
  target_include_directories(dragon_check_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/check ${MPFI_INCLUDE_DIR})
  target_compile_options(dragon_check_core PRIVATE ${DRAGON_WARN_C})
  target_link_libraries(dragon_check_core PUBLIC dragon::dragon ${MPFI_LIB} ${MPFR_LIB} ${GMP_LIB} PkgConfig::JANSSON m)
  add_executable(dragon-check check/main.c)
  target_compile_options(dragon-check PRIVATE ${DRAGON_WARN_C})
  target_link_libraries(dragon-check PRIVATE dragon_check_core)
endif()

# ---- benchmarks (not tests; not in the sanitizer build, which only runs tests) ----
if(NOT DRAGON_SANITIZE)
  add_executable(dragon-bench bench/bench.c)
  target_link_libraries(dragon-bench PRIVATE dragon::dragon)
endif()

# ---- tests -------------------------------------------------------------------
if(DRAGON_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DRAGON_VERIFY AND NOT DRAGON_SANITIZE)
  add_executable(dragon-verify-bench bench/bench_verify.cpp)
  target_link_libraries(dragon-verify-bench PRIVATE dragon_verify_core)
endif()

# ---- install, pkg-config, CMake package, man pages, completion, Debian packages ----
# Three components, the Debian way: "lib" (libdragon0: the shared library), "dev"
# (libdragon-dev: headers, the static library, the .so link, pkg-config and CMake
# files), "bin" (dragon: the commands, man pages, completion, cases, documents).
include(CMakePackageConfigHelpers)
set(DRAGON_MAINTAINER "Dragon maintainers <maintainers@users.noreply.dragon.example>" CACHE STRING
    "the Maintainer of the Debian packages")
install(TARGETS dragon RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT bin)
if(DRAGON_VERIFY)
  install(TARGETS dragon-verify dragon-check RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT bin)
endif()
install(TARGETS dragon_shared EXPORT dragonTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT lib NAMELINK_COMPONENT dev
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(TARGETS dragon_lib EXPORT dragonTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(FILES include/dragon.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
install(DIRECTORY include/dragon DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/dragon/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dragon COMPONENT dev)
file(RELATIVE_PATH DRAGON_PC_TO_PREFIX "${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig" "${CMAKE_INSTALL_PREFIX}")
configure_file(scripts/dragon.pc.in ${CMAKE_CURRENT_BINARY_DIR}/dragon.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/dragon.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)
install(EXPORT dragonTargets NAMESPACE dragon:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dragon COMPONENT dev)
configure_package_config_file(scripts/dragonConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/dragonConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dragon)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/dragonConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/dragonConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/dragonConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dragon COMPONENT dev)
# man pages, written in docs/man, installed compressed (gzip -n: reproducible)
find_program(GZIP gzip REQUIRED)
foreach(page dragon.1 dragon-verify.1 dragon-check.1)
  configure_file(docs/man/${page} ${CMAKE_CURRENT_BINARY_DIR}/man/${page} @ONLY)  # the version
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${page}.gz
    COMMAND ${GZIP} -9 -n -c ${CMAKE_CURRENT_BINARY_DIR}/man/${page} > ${CMAKE_CURRENT_BINARY_DIR}/${page}.gz
    DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/man/${page} VERBATIM)
  list(APPEND DRAGON_MAN ${CMAKE_CURRENT_BINARY_DIR}/${page}.gz)
endforeach()
add_custom_target(dragon_man ALL DEPENDS ${DRAGON_MAN})
install(FILES ${DRAGON_MAN} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT bin)
install(FILES scripts/completion/dragon.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME dragon COMPONENT bin)
install(FILES scripts/completion/dragon.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME dragon-verify COMPONENT bin)
install(DIRECTORY cases/ DESTINATION ${CMAKE_INSTALL_DATADIR}/dragon/cases COMPONENT bin FILES_MATCHING PATTERN "*.json")
install(FILES README.md NEWS.md LICENSE docs/design.md docs/schema/certificate-1.schema.json DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT bin)
# each package's copyright file, Debian's machine-readable format
configure_file(scripts/debian/copyright ${CMAKE_CURRENT_BINARY_DIR}/copyright @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/copyright DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/dragon COMPONENT bin)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/copyright DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/libdragon0 COMPONENT lib)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/copyright DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/libdragon-dev COMPONENT dev)

set(CPACK_PACKAGE_NAME dragon)
set(CPACK_PACKAGE_VENDOR "The dragon developers")
set(CPACK_PACKAGE_CONTACT "${DRAGON_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${DRAGON_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "bench-dragon kinematics solver and rigorous verifier")
set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_CURRENT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL lib dev bin)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # Depends of lib and bin from the shared libraries they link
set(CPACK_DEBIAN_LIB_PACKAGE_NAME libdragon0)
set(CPACK_DEBIAN_LIB_PACKAGE_SECTION libs)
set(CPACK_DEBIAN_LIB_DESCRIPTION "bench-dragon kinematics library: shared library
 libdragon computes the positions and exact speeds of a bench-dragon troupe on
 its path, first collisions, minimum pitches, the U-turn and the head-speed limit.
 This package holds the shared library.")
set(CPACK_DEBIAN_LIB_PACKAGE_GENERATE_SHLIBS ON)  # shlibs and the ldconfig trigger
set(CPACK_DEBIAN_DEV_PACKAGE_NAME libdragon-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_SHLIBDEPS OFF)
# what dragon.pc's Requires.private and the CMake package's static target need on a machine
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "libdragon0 (= ${PROJECT_VERSION}), libjansson-dev, libxlsxwriter-dev, libcairo2-dev, pkg-config")
set(CPACK_DEBIAN_DEV_DESCRIPTION "bench-dragon kinematics library: development files
 Headers, the static library, the pkg-config file and the CMake package
 (dragon::dragon, dragon::dragon_static) of libdragon.")
set(CPACK_DEBIAN_BIN_PACKAGE_NAME dragon)
set(CPACK_DEBIAN_BIN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_BIN_DESCRIPTION "bench-dragon kinematics solver and rigorous verifier
 dragon solves the kinematics of a bench-dragon troupe (positions, exact speeds,
 first collision, minimum pitch, U-turn, head-speed limit) and writes the
 contest's workbooks and pictures; dragon-verify certifies or refutes claims
 about it with Arb ball arithmetic and CGAL exact predicates.")
include(CPack)
