# Every tests/test_*.cpp is one GoogleTest executable run by CTest.
# Files named tests/slow_*.cpp hold the long validations: label "slow", opt-in
# (make test-slow), left out of the default make test.
include(GoogleTest)
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
file(GLOB slow_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slow_*.cpp)
file(GLOB reference_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)

# The reference solutions (tests/reference: kinetic theory, the bouncing-ball
# map), independent of the engine: the tests' oracles, and the benchmark's
# check that the gas it times is the right physics.
add_library(granular_reference STATIC ${reference_sources})
target_link_libraries(granular_reference PUBLIC GSL::gsl)
target_include_directories(granular_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})

# Every test has the flags of test_support, so that one precompiled header
# serves them all (GRANULAR_PRECOMPILED_HEADERS): the paths a test needs are
# defined for every test. The executables the tests run end to end are the
# runner's (GRANULAR_EXECUTABLE) and the claim drivers' (GRANULAR_DRIVER_DIR).
add_library(test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support.cpp)
target_link_libraries(test_support PUBLIC granular_reference granular_model GTest::gtest)
target_include_directories(test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_support PUBLIC GRANULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           GRANULAR_EXECUTABLE="$<TARGET_FILE:granular>" GRANULAR_DRIVER_DIR="$<TARGET_FILE_DIR:fig2>")
if(GRANULAR_PRECOMPILED_HEADERS)
  target_precompile_headers(test_support PRIVATE <gtest/gtest.h> ${GRANULAR_COMMON_HEADERS})
endif()

# The sanitizer build (make test-sanitize) runs the tests labelled "sanitize":
# the default suite but for these executables, which run large scenes (a
# Figure 1 scene at full size, a settled bed of 2000 spheres for 100 time units,
# the Figure 1 pipeline over tens of cycles) or whole quick presets of the
# sweep drivers. Under the sanitizers at -O1 they take 15 minutes (the full-size
# scene), 9 (the two Figure 1 regressions), more than 12 (the settled bed at 5000 spheres,
# stopped there) and 2 (test_sweep) on the 2-core machine, and CI's budget of
# 30 minutes (docs/testing.md) holds only without them; the engine's paths
# they take are those the small scenes of the other tests take.
set(not_sanitized test_full_size_smoke test_settled_bed test_fig1_regression test_sweep)

# `cmake --build DIR --target all_tests` builds the test executables alone
# (with the drivers that the tests run); sanitize_tests, those of the tests
# labelled sanitize alone: no claim driver but compare, which the sanitizer
# build does not run (building them under the sanitizers took 20 minutes of
# a core of the 2-core machine, more than their runs).
add_custom_target(all_tests)
add_custom_target(sanitize_tests)

# CTest starts the costliest tests first (COST), so that none of the longest
# starts last and runs alone at the end of a parallel suite: a clean clone has
# no timings of an earlier run to order them by. The cost is about the seconds
# of one core that an executable's longest test takes in Release: it is one
# per executable, since gtest_discover_tests gives all of an executable's
# tests the same properties.
set(cost_test_settled_bed 120)
set(cost_test_layer_record 60)
set(cost_test_full_size_smoke 55)
set(cost_test_determinism 50)
set(cost_test_engine_oracle 45)
set(cost_test_runner_safety 30)
set(cost_test_fig1_regression 30)

foreach(src IN LISTS test_sources slow_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE test_support GTest::gtest_main)
  if(GRANULAR_PRECOMPILED_HEADERS)
    target_precompile_headers(${name} REUSE_FROM test_support)
  endif()
  add_dependencies(all_tests ${name})
  set(cost 0)
  if(DEFINED cost_${name})
    set(cost ${cost_${name}})
  endif()
  if(src IN_LIST slow_sources)
    gtest_discover_tests(${name} PROPERTIES LABELS slow DISCOVERY_TIMEOUT 60)
  elseif(name IN_LIST not_sanitized)
    gtest_discover_tests(${name} PROPERTIES LABELS fast COST ${cost} DISCOVERY_TIMEOUT 60)
  else()
    # LABELS twice: gtest_discover_tests flattens a list-valued property (CMake
    # issue 17812), and CTest adds the labels of repeated LABELS up.
    gtest_discover_tests(${name} PROPERTIES LABELS fast LABELS sanitize COST ${cost} DISCOVERY_TIMEOUT 60)
    add_dependencies(sanitize_tests ${name})
  endif()
endforeach()

# The claim drivers that tests run end to end through their command line
# (GRANULAR_DRIVER_DIR), built first.
add_dependencies(test_sweep ${GRANULAR_SWEEP_CLAIMS} ${GRANULAR_DERIVED_CLAIMS})

# The tests of the granular runner's command line start the executable itself
# (GRANULAR_EXECUTABLE), and need it built first.
foreach(name test_granular_cli test_kill_resume)
  add_dependencies(${name} granular)
endforeach()

add_test(NAME citation_version COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_version.cmake)
set_tests_properties(citation_version PROPERTIES LABELS "fast;sanitize")

# make verify recomputes every summary, verdict and the report from the
# committed data with these drivers; the test checks that it passes the
# committed tree and fails on a changed verdict and a changed report (label
# script: it tests the script, so make test-clang leaves it to gcc's run).
# make test-clang runs the first part alone (label compiler): the drivers of
# the other compiler over every committed result, which must give the same
# rows, summaries and verdicts (a class at a threshold could read otherwise).
set(verify_drivers fig1 fig4 cost_error one_ball ${GRANULAR_SWEEP_CLAIMS} ${GRANULAR_DERIVED_CLAIMS} report same_result
    paper_tex)
add_dependencies(all_tests ${verify_drivers})
add_test(NAME verify_detects_a_changed_result
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_verify.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(verify_detects_a_changed_result PROPERTIES LABELS "fast;script" COST 150)
add_test(NAME verify_passes_the_committed_tree
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_verify.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} clean)
set_tests_properties(verify_passes_the_committed_tree PROPERTIES LABELS compiler COST 130)

# make compare (experiments/compare.cpp) on a copy of the committed tree and on
# one with a changed wavelength and verdict.
add_dependencies(all_tests compare)
add_dependencies(sanitize_tests compare)
add_test(NAME compare_names_what_differs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(compare_names_what_differs PROPERTIES LABELS "fast;sanitize")
