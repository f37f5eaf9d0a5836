# One small driver per claim, plus the general runner.
#
# The drivers hold no hot loop: the engine and the measurements they call are
# the library's, built at -O3. Their own files are command lines, tables and
# verdicts, so they are built at -O1, which halves the build of those that
# parse their command line with CLI11 (its inline code is most of it) and
# gives the same bits: no optimisation level contracts or reassociates
# floating-point arithmetic (-ffp-contract=off, no -ffast-math).
#
# granular_driver(NAME [CLI11]): CLI11 for a driver that parses its own command
# line with CLI11. Those share one precompiled header, the runner's, CLI11 in
# it (GRANULAR_PRECOMPILED_HEADERS). The sweep drivers' command line is
# model/run/sweep_cli.cpp's: loading that header would cost them more than
# their own includes do.
function(granular_driver name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE granular_model)
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  if(ARGN STREQUAL "CLI11")
    target_link_libraries(${name} PRIVATE CLI11::CLI11)
    if(GRANULAR_PRECOMPILED_HEADERS AND name STREQUAL "granular")
      target_precompile_headers(granular PRIVATE <CLI/CLI.hpp> ${GRANULAR_COMMON_HEADERS})
    elseif(GRANULAR_PRECOMPILED_HEADERS)
      target_precompile_headers(${name} REUSE_FROM granular)
    endif()
  endif()
endfunction()

foreach(driver IN ITEMS granular fig1 cost_error fig4 one_ball report compare paper_tex)
  granular_driver(${driver} CLI11)
endforeach()
granular_driver(same_result)

# A driver per claim with a sweep of its own (configs/claims.csv), one file
# each; their command line is model/run/sweep_cli.hpp.
foreach(claim IN LISTS GRANULAR_SWEEP_CLAIMS)
  granular_driver(${claim})
endforeach()

# A driver per claim judged from other claims' points (an empty sweep), reading ROOT.
foreach(claim IN LISTS GRANULAR_DERIVED_CLAIMS)
  granular_driver(${claim} CLI11)
endforeach()
