find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
function(dragon_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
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
  dragon_test(test_verify_uturn SOURCES test_verify_uturn.cpp LIBS dragon_verify_core LABELS "verify;sanitize")
  dragon_test(test_shortcuts SOURCES test_shortcuts.cpp LIBS dragon_verify_core LABELS "verify;sanitize")
  dragon_test(test_verify_soundness SOURCES test_verify_soundness.cpp LIBS dragon_verify_core LABELS "verify;sanitize")
  # the long certifications: every shipped case, and the near-tangent sweeps
  # every shipped case, in the default run (and so in CI): each verdict must match
  # its expect (about 90 s on 2 cores); cases/long/ stays behind the long label
  file(GLOB DRAGON_CASES ${PROJECT_SOURCE_DIR}/cases/*.json)
  add_test(NAME all_cases COMMAND dragon-verify --no-progress ${DRAGON_CASES})
  set_tests_properties(all_cases PROPERTIES LABELS "verify;cases")
  # the audit (dragon-verify --audit): a bounded run by default (fixed seeds, under
  # 2 minutes on 2 cores), the long one behind the long label; 0 refuted or red
  add_test(NAME audit_bounded COMMAND dragon-verify --audit 600 --seed 1 --kinds state,collision_at,uturn_state
           --no-progress --budget 30 --out ${CMAKE_CURRENT_BINARY_DIR}/audit-refuted)
  add_test(NAME audit_bounded_continuum COMMAND dragon-verify --audit 12 --seed 1 --kinds first_collision
           --no-progress --budget 20 --out ${CMAKE_CURRENT_BINARY_DIR}/audit-refuted)
  add_test(NAME audit_bounded_pitch_speed COMMAND dragon-verify --audit 4 --seed 5 --kinds min_pitch,max_head_speed
           --no-progress --budget 10 --out ${CMAKE_CURRENT_BINARY_DIR}/audit-refuted)
  set_tests_properties(audit_bounded audit_bounded_continuum audit_bounded_pitch_speed PROPERTIES LABELS "verify;audit")
  add_test(NAME audit_long COMMAND dragon-verify --audit 10000 --seed 2 --kinds state,collision_at,uturn_state
           --no-progress --budget 60 --out ${CMAKE_CURRENT_BINARY_DIR}/audit-refuted)
  add_test(NAME audit_long_continuum COMMAND dragon-verify --audit 200 --seed 3 --kinds first_collision
           --no-progress --budget 60 --out ${CMAKE_CURRENT_BINARY_DIR}/audit-refuted)
  add_test(NAME audit_long_pitch_speed COMMAND dragon-verify --audit 40 --seed 4 --kinds min_pitch,max_head_speed
           --no-progress --budget 60 --out ${CMAKE_CURRENT_BINARY_DIR}/audit-refuted)
  set_tests_properties(audit_long audit_long_continuum audit_long_pitch_speed PROPERTIES LABELS "long")
  # wrong answers of the solver the audit found and the verifier must keep refuting
  file(GLOB DRAGON_BUG_CASES ${PROJECT_SOURCE_DIR}/cases/solver-bugs/*.json)
  add_test(NAME solver_bug_cases COMMAND dragon-verify --no-progress ${DRAGON_BUG_CASES})
  set_tests_properties(solver_bug_cases PROPERTIES LABELS "verify;cases")
  # the audit's failures after their fix: the fixed solver's answers, decided as expected
  file(GLOB DRAGON_REGRESS_CASES ${PROJECT_SOURCE_DIR}/cases/regress/*.json)
  add_test(NAME regress_cases COMMAND dragon-verify --no-progress ${DRAGON_REGRESS_CASES})
  set_tests_properties(regress_cases PROPERTIES LABELS "verify;cases")
  file(GLOB DRAGON_LONG_CASES ${PROJECT_SOURCE_DIR}/cases/long/*.json)
  add_test(NAME long_cases COMMAND dragon-verify --no-progress --budget 900 ${DRAGON_LONG_CASES})
  set_tests_properties(long_cases PROPERTIES LABELS "long")
  add_test(NAME tighten_first_collision COMMAND dragon-verify --tighten ${PROJECT_SOURCE_DIR}/cases/dragon-first-collision.json)
  set_tests_properties(tighten_first_collision PROPERTIES LABELS "long" PASS_REGULAR_EXPRESSION "CERTIFIED .*certified digits: T\\* in \\[412\\.47383768")
  add_test(NAME test_sweep_long COMMAND test_sweep --run_test=near_tangent_pitches)
  set_tests_properties(test_sweep_long PROPERTIES LABELS "long")
  target_compile_definitions(test_verify_cli PRIVATE DRAGON_VERIFY_BIN="$<TARGET_FILE:dragon-verify>")
  dragon_test(test_workbook SOURCES test_workbook.cpp LIBS dragon_verify_core LABELS "verify")
  add_dependencies(test_workbook dragon dragon-verify)
  target_compile_definitions(test_workbook PRIVATE DRAGON_VERIFY_BIN="$<TARGET_FILE:dragon-verify>")
  dragon_test(test_workbook_replay SOURCES test_workbook_replay.cpp LIBS dragon_verify_core LABELS "verify;sanitize")
  # the browser viewer, in headless chromium (a few seconds; run by default and in CI)
  dragon_test(test_view SOURCES test_view.cpp LIBS PkgConfig::CAIRO LABELS "browser")
  add_dependencies(test_view dragon dragon-verify)
  target_compile_definitions(test_view PRIVATE DRAGON_VERIFY_BIN="$<TARGET_FILE:dragon-verify>")
  add_dependencies(test_verify_cli dragon-verify)
endif()

# the kinematics core links alone (no jansson, libxlsxwriter or cairo)
add_executable(core_only core_only.c)
target_link_libraries(core_only PRIVATE dragon_core)
add_test(NAME core_only COMMAND core_only)
set_tests_properties(core_only PROPERTIES LABELS "sanitize;solver")
# install, consumers, man pages, completion; the Debian package
add_test(NAME install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install PROPERTIES LABELS "install" PASS_REGULAR_EXPRESSION "install test: all checks passed")
add_test(NAME deb_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(deb_package PROPERTIES LABELS "install" PASS_REGULAR_EXPRESSION "deb test: all checks passed")
# --version of both commands
add_test(NAME version_dragon COMMAND dragon --version)
set_tests_properties(version_dragon PROPERTIES LABELS "solver" PASS_REGULAR_EXPRESSION "^dragon ${PROJECT_VERSION}\n$")
if(DRAGON_VERIFY)
  add_test(NAME version_dragon_verify COMMAND dragon-verify --version)
  set_tests_properties(version_dragon_verify PROPERTIES LABELS "verify" PASS_REGULAR_EXPRESSION
    "^dragon-verify ${PROJECT_VERSION}\nCGAL [0-9.]+\nGMP [0-9.]+ \\(built with [0-9.]+\\)\nMPFR [0-9.]+ \\(built with [0-9.]+\\)\nFLINT [0-9.]+ \\(built with [0-9.]+\\)\nArb [0-9.]+ \\(built with [0-9.]+\\)\n$")
endif()
