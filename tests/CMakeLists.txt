find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
# A sanitizer build (DRAGON_SANITIZE, build-asan/ of scripts/test.sh) runs only the
# tests labelled sanitize, so it compiles only those: the other test programs
# (workbooks, the browser pages) cost ~150 s of CPU there and would never run.
function(dragon_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(DRAGON_SANITIZE AND NOT "sanitize" IN_LIST T_LABELS)
    return()
  endif()
  add_executable(${name} ${T_SOURCES})
  # The test programs' own code is Boost.Test's macros around calls into the
  # libraries, which keep their optimisation: -Og -g1 compiles a test file
  # 3-5 times faster than -O2 -g (49 s -> 11 s for test_shortcuts.cpp under
  # ASan) and costs the runs nothing measurable.
  target_compile_options(${name} PRIVATE -Og -g1)
  target_link_libraries(${name} PRIVATE ${T_LIBS} Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK
    DRAGON_BIN="$<TARGET_FILE:dragon>" DRAGON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  # fontconfig's process-long font cache is not a leak of ours (tests/lsan.supp)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp")
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

dragon_test(test_spiral SOURCES test_spiral.cpp LIBS dragon::dragon LABELS "sanitize;solver")
dragon_test(test_chain SOURCES test_chain.cpp LIBS dragon::dragon LABELS "sanitize;solver")
dragon_test(test_geom SOURCES test_geom.cpp LIBS dragon::dragon LABELS "sanitize;solver")
dragon_test(test_collide SOURCES test_collide.cpp LIBS dragon::dragon LABELS "sanitize;solver")
dragon_test(test_casefile SOURCES test_casefile.cpp LIBS dragon::dragon LABELS "sanitize;solver")
dragon_test(test_uturn SOURCES test_uturn.cpp LIBS dragon::dragon LABELS "sanitize;solver")
dragon_test(test_path SOURCES test_path.cpp LIBS dragon::dragon LABELS "sanitize;solver")
dragon_test(test_draw SOURCES test_draw.cpp LIBS dragon::dragon PkgConfig::CAIRO LABELS "sanitize;solver")
add_dependencies(test_draw dragon)
dragon_test(test_cli SOURCES test_cli.cpp LIBS dragon::dragon LABELS "sanitize;solver")
add_dependencies(test_cli dragon)
dragon_test(test_output SOURCES test_output.cpp LIBS dragon::dragon LABELS "sanitize;solver")
add_dependencies(test_output dragon)

if(DRAGON_VERIFY)
  dragon_test(test_verify SOURCES test_verify.cpp LIBS dragon_verify_core LABELS "verify;sanitize")
  dragon_test(test_verify_cli SOURCES test_verify_cli.cpp LIBS dragon::dragon LABELS "verify;sanitize")
  dragon_test(test_sweep SOURCES test_sweep.cpp LIBS dragon_verify_core LABELS "verify;sanitize")
  dragon_test(test_fast SOURCES test_fast.cpp LIBS dragon_verify_core LABELS "verify;sanitize")
  dragon_test(test_tangency SOURCES test_tangency.cpp LIBS dragon_verify_core LABELS "verify;sanitize")
  dragon_test(test_verify_uturn SOURCES test_verify_uturn.cpp LIBS dragon_verify_core LABELS "verify;sanitize")
  dragon_test(test_verify_path SOURCES test_verify_path.cpp LIBS dragon_verify_core LABELS "verify;sanitize")
  dragon_test(test_shortcuts SOURCES test_shortcuts.cpp LIBS dragon_verify_core LABELS "verify;sanitize")
  dragon_test(test_verify_soundness SOURCES test_verify_soundness.cpp LIBS dragon_verify_core LABELS "verify;sanitize")
  # every shipped case, in the default run (and so in CI): each verdict must match
  # its expect (70-200 s on 2 cores, by how loaded the machine is); cases/long/ (none at present) stays behind
  # the long label
  file(GLOB DRAGON_CASES ${PROJECT_SOURCE_DIR}/cases/*.json)
  add_test(NAME all_cases COMMAND dragon-verify --no-progress ${DRAGON_CASES})
  set_tests_properties(all_cases PROPERTIES LABELS "verify;cases")
  # the audit (dragon-verify --audit): a bounded run by default (fixed seeds, under
  # 2 minutes on 2 cores), the long one behind the long label; 0 refuted or red
  function(dragon_audit name n seed kinds budget labels)
    add_test(NAME ${name} COMMAND dragon-verify --audit ${n} --seed ${seed} --kinds ${kinds}
             --no-progress --budget ${budget} --out ${CMAKE_CURRENT_BINARY_DIR}/audit-refuted ${ARGN})
    set_tests_properties(${name} PROPERTIES LABELS "${labels}")
  endfunction()
  dragon_audit(audit_bounded 600 1 state,collision_at,uturn_state 30 "verify;audit")
  dragon_audit(audit_bounded_continuum 12 1 first_collision 20 "verify;audit")
  dragon_audit(audit_bounded_pitch_speed 4 5 min_pitch,max_head_speed 10 "verify;audit")
  # random troupes on random paths (--paths random)
  dragon_audit(audit_bounded_paths 60 6 state,collision_at,first_collision,max_head_speed 20 "verify;audit" --paths random)
  dragon_audit(audit_long 10000 2 state,collision_at,uturn_state 60 "long")
  dragon_audit(audit_long_paths 1000 8 state,collision_at 60 "long" --paths random)
  dragon_audit(audit_long_paths_continuum 200 9 first_collision,max_head_speed 60 "long" --paths random)
  dragon_audit(audit_long_continuum 200 3 first_collision 60 "long")
  dragon_audit(audit_long_pitch_speed 40 4 min_pitch,max_head_speed 60 "long")
  # wrong answers of the solver the audit found and the verifier must keep refuting
  file(GLOB DRAGON_BUG_CASES ${PROJECT_SOURCE_DIR}/cases/solver-bugs/*.json)
  add_test(NAME solver_bug_cases COMMAND dragon-verify --no-progress ${DRAGON_BUG_CASES})
  set_tests_properties(solver_bug_cases PROPERTIES LABELS "verify;cases")
  # the audit's failures after their fix: the fixed solver's answers, decided as expected
  file(GLOB DRAGON_REGRESS_CASES ${PROJECT_SOURCE_DIR}/cases/regress/*.json)
  add_test(NAME regress_cases COMMAND dragon-verify --no-progress ${DRAGON_REGRESS_CASES})
  set_tests_properties(regress_cases PROPERTIES LABELS "verify;cases")
  file(GLOB DRAGON_LONG_CASES ${PROJECT_SOURCE_DIR}/cases/long/*.json)
  if(DRAGON_LONG_CASES)
    add_test(NAME long_cases COMMAND dragon-verify --no-progress --budget 900 ${DRAGON_LONG_CASES})
    set_tests_properties(long_cases PROPERTIES LABELS "long")
  endif()
  # --tighten: 12 certified digits of each number (brackets no wider than 1e-12)
  foreach(t first-collision min-pitch max-head-speed uturn)
    add_test(NAME tighten_${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tighten_test.sh $<TARGET_FILE:dragon-verify>
             ${PROJECT_SOURCE_DIR}/cases/dragon-${t}.json)
    set_tests_properties(tighten_${t} PROPERTIES LABELS "verify;cases")
  endforeach()
  # the atlas (atlas.h): grids, manifests, merging, two small atlases; and GNU parallel's
  # way (one job per point file, the local host as an sshlogin) merged equal to one process
  dragon_test(test_atlas SOURCES test_atlas.cpp LIBS dragon_verify_core LABELS "verify;sanitize")
  if(NOT DRAGON_SANITIZE)
    add_test(NAME atlas_parallel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/atlas_parallel_test.sh $<TARGET_FILE:dragon-verify>)
    set_tests_properties(atlas_parallel PROPERTIES LABELS "verify" PASS_REGULAR_EXPRESSION "atlas parallel test: all checks passed")
  endif()
  add_test(NAME test_sweep_long COMMAND test_sweep --run_test=near_tangent_pitches)
  set_tests_properties(test_sweep_long PROPERTIES LABELS "long")
  target_compile_definitions(test_verify_cli PRIVATE DRAGON_VERIFY_BIN="$<TARGET_FILE:dragon-verify>")
  dragon_test(test_workbook_replay SOURCES test_workbook_replay.cpp LIBS dragon_verify_core LABELS "verify;sanitize")
endif()
if(DRAGON_VERIFY AND NOT DRAGON_SANITIZE)
  dragon_test(test_workbook SOURCES test_workbook.cpp LIBS dragon_verify_core LABELS "verify")
  add_dependencies(test_workbook dragon dragon-verify)
  target_compile_definitions(test_workbook PRIVATE DRAGON_VERIFY_BIN="$<TARGET_FILE:dragon-verify>")
  dragon_test(test_workbook_layout SOURCES test_workbook_layout.cpp LIBS dragon::dragon LABELS "verify")
  add_dependencies(test_workbook_layout dragon dragon-verify)
  target_compile_definitions(test_workbook_layout PRIVATE DRAGON_VERIFY_BIN="$<TARGET_FILE:dragon-verify>")
  # the workbook report page, driven in headless chromium over the DevTools protocol
  dragon_test(test_report_page SOURCES test_report_page.cpp LIBS dragon::dragon LABELS "browser")
  add_dependencies(test_report_page dragon dragon-verify)
  target_compile_definitions(test_report_page PRIVATE DRAGON_VERIFY_BIN="$<TARGET_FILE:dragon-verify>")
  # the browser viewer, in headless chromium (a few seconds; run by default and in CI)
  dragon_test(test_view SOURCES test_view.cpp LIBS PkgConfig::CAIRO PkgConfig::JANSSON LABELS "browser")
  add_dependencies(test_view dragon dragon-verify)
  target_compile_definitions(test_view PRIVATE DRAGON_VERIFY_BIN="$<TARGET_FILE:dragon-verify>")
endif()
if(DRAGON_VERIFY)
  add_dependencies(test_verify_cli dragon-verify)
  # the independent checker against dragon-verify's certificates (check/)
  dragon_test(test_check SOURCES test_check.cpp LIBS dragon::dragon PkgConfig::JANSSON LABELS "verify;sanitize")
  add_dependencies(test_check dragon-verify dragon-check)
  # the checker's box chains against its point chains, and its ratios' derivatives against
  # their difference quotients (linked with check/'s code, not with verify/'s)
  dragon_test(test_check_chain SOURCES test_check_chain.cpp LIBS dragon_check_core LABELS "verify;sanitize")
  target_compile_definitions(test_check PRIVATE DRAGON_VERIFY_BIN="$<TARGET_FILE:dragon-verify>" DRAGON_CHECK_BIN="$<TARGET_FILE:dragon-check>")
  # every shipped case's certificate re-checked and accepted, none left unchecked (issue
  # #27's "done when"; ~12 min on 2 cores: a sweep costs the checker 16-35 times its proof)
  add_test(NAME shipped_certificates COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-certificates.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(shipped_certificates PROPERTIES LABELS "long" TIMEOUT 3600
                       PASS_REGULAR_EXPRESSION "check-certificates: [0-9]+ certificates, [0-9]+ accepted, 0 rejected, 0 not checked")
  # the audit's random claims of every kind on the spiral and the U-turn, certified and
  # re-checked (~3 min on 2 cores); those on random paths are in test_check
  add_test(NAME audit_certificates COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-certificates.sh ${CMAKE_BINARY_DIR} --audit 40 --seed 3)
  set_tests_properties(audit_certificates PROPERTIES LABELS "long" TIMEOUT 3600
                       PASS_REGULAR_EXPRESSION "check-certificates: [0-9]+ certificates, [0-9]+ accepted, 0 rejected, 0 not checked")
endif()

# the kinematics core links alone (no jansson, libxlsxwriter or cairo)
add_executable(core_only core_only.c)
target_link_libraries(core_only PRIVATE dragon_core)
add_test(NAME core_only COMMAND core_only)
set_tests_properties(core_only PROPERTIES LABELS "sanitize;solver")
# install, consumers, man pages, completion; the Debian package
add_test(NAME install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install PROPERTIES LABELS "install" PASS_REGULAR_EXPRESSION "install test: all checks passed")
add_test(NAME deb_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(deb_package PROPERTIES LABELS "install" PASS_REGULAR_EXPRESSION "deb test: all checks passed")
# --version of both commands
add_test(NAME version_dragon COMMAND dragon --version)
set_tests_properties(version_dragon PROPERTIES LABELS "solver" PASS_REGULAR_EXPRESSION "^dragon ${PROJECT_VERSION}\n$")
if(DRAGON_VERIFY)
  add_test(NAME version_dragon_verify COMMAND dragon-verify --version)
  set_tests_properties(version_dragon_verify PROPERTIES LABELS "verify" PASS_REGULAR_EXPRESSION
    "^dragon-verify ${PROJECT_VERSION}\nCGAL [0-9.]+\nGMP [0-9.]+ \\(built with [0-9.]+\\)\nMPFR [0-9.]+ \\(built with [0-9.]+\\)\nFLINT [0-9.]+ \\(built with [0-9.]+\\)\nArb [0-9.]+ \\(built with [0-9.]+\\)\n$")
endif()
