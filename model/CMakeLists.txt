# The model library, in four parts, each a target that depends only on those
# above it in this file (docs/layout.md):
#   engine   the physics and the event loop: particles, flight, drive, contact,
#            predictions, cell grid, scheduler, scene parameters, simulation
#   io       files: atomic writes, HDF5, CSV, provenance (commit, machine)
#   observe  what is measured of a layer: height field, spectrum, pattern,
#            layer flight and record, settling
#   run      runs of scenes: scene files, checkpoints, the runner, snapshots,
#            points run until settled, sweeps of points and their command line
#   theory   the one-ball model of the paper's heuristics (Gamma alone, in units
#            of A and T; needs no part of the engine, only GSL's root finder)
# granular_model is all of them, for the drivers, the tests and the benchmark.
function(granular_part name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_library(granular_${name} STATIC ${sources})
  target_include_directories(granular_${name} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

granular_part(engine)
target_link_libraries(granular_engine PUBLIC Eigen3::Eigen)
target_compile_definitions(granular_engine PUBLIC EIGEN_DONT_PARALLELIZE)

granular_part(io)
target_link_libraries(granular_io PUBLIC ${HDF5_C_LIBRARIES})
target_include_directories(granular_io PUBLIC ${HDF5_C_INCLUDE_DIRS})

granular_part(observe)
target_link_libraries(granular_observe PUBLIC granular_engine granular_io GSL::gsl)

granular_part(run)
target_link_libraries(granular_run PUBLIC granular_observe tomlplusplus::tomlplusplus CLI11::CLI11)
# The sweep drivers' command line holds no hot loop: -O1, as the drivers
# (experiments/CMakeLists.txt says why), which halves its build.
set_source_files_properties(run/sweep_cli.cpp PROPERTIES COMPILE_OPTIONS $<$<CONFIG:Release>:-O1>)

granular_part(theory)
target_link_libraries(granular_theory PUBLIC GSL::gsl)

add_library(granular_model INTERFACE)
target_link_libraries(granular_model INTERFACE granular_run granular_theory)

# The commit a binary was built from, for the provenance of every summary:
# asked of git at every build (not only at configure time, which a plain
# `cmake --build` after a commit would skip), and written to commit.hpp only
# when it changes, so that an unchanged commit rebuilds nothing.
add_custom_target(granular_commit ALL
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/commit.hpp
                          -P ${CMAKE_CURRENT_SOURCE_DIR}/commit.cmake
                  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/commit.hpp
                  COMMENT "Reading the commit")
add_dependencies(granular_io granular_commit)
target_include_directories(granular_io PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
