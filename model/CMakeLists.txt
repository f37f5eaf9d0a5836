# The model library: one header per concept, physics kernels as pure functions.
file(GLOB model_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(granular_model STATIC ${model_sources})
target_include_directories(granular_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(granular_model PUBLIC Eigen3::Eigen GSL::gsl tomlplusplus::tomlplusplus
                      ${HDF5_C_LIBRARIES})
target_include_directories(granular_model PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(granular_model PUBLIC EIGEN_DONT_PARALLELIZE)

# The commit a binary was built from, for the provenance of every summary.
# The index is refreshed first: a file touched but unchanged is not "dirty".
execute_process(COMMAND git update-index -q --refresh WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_QUIET ERROR_QUIET)
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE granular_commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT granular_commit)
  set(granular_commit "unknown")
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/provenance.cpp PROPERTIES
                            COMPILE_DEFINITIONS GRANULAR_COMMIT="${granular_commit}")
