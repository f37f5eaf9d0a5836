cmake_minimum_required(VERSION 3.20)
# The version lives in VERSION alone (CITATION.cff repeats it; the test
# citation_version checks that the two agree).
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/VERSION" granular_version)
string(STRIP "${granular_version}" granular_version)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/VERSION")
project(granular_layer VERSION ${granular_version} LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Pinned numbers must not depend on value-changing optimisations: no -ffast-math,
# and no fused multiply-add contraction, so the bits depend only on the compiler
# and the maths library (sin, cos, pow), not on the instruction set.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
# GCC 12 reports a false -Wrestrict inside std::string concatenation (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(GTest REQUIRED)

# Precompiled headers: the external headers that nearly every file includes
# (Eigen, the standard library; CLI11 for the drivers, GoogleTest for the
# tests) parsed once per family of targets with the same flags (the drivers,
# experiments/; the tests, tests/) instead of once per file. They cut CI's
# builds by minutes (docs/testing.md). Off, every file parses its own
# includes, which checks that each includes what it uses.
option(GRANULAR_PRECOMPILED_HEADERS "precompile the common external headers of the drivers and the tests" ON)
set(GRANULAR_COMMON_HEADERS <Eigen/Core> <Eigen/Geometry> <algorithm> <cmath> <cstdint> <filesystem> <functional>
    <limits> <map> <optional> <sstream> <string> <vector>)

# The claims, from configs/claims.csv (the one place a claim is registered):
# those with a sweep of their own and those judged from other claims' points
# (an empty sweep). Their drivers are built in experiments/, and tests/ runs
# each sweep's quick preset and make verify with them.
set(claims_file "${CMAKE_CURRENT_SOURCE_DIR}/configs/claims.csv")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${claims_file}")
file(READ "${claims_file}" claims_text)
foreach(kind IN ITEMS SWEEP DERIVED)
  if(kind STREQUAL "SWEEP")
    string(REGEX MATCHALL "\n[a-z0-9_]+,[^,\n]*,configs/sweeps/" claim_heads "${claims_text}")
  else()
    string(REGEX MATCHALL "\n[a-z0-9_]+,[^,\n]*,," claim_heads "${claims_text}")
  endif()
  set(GRANULAR_${kind}_CLAIMS "")
  foreach(head IN LISTS claim_heads)
    string(REGEX MATCH "[a-z0-9_]+" claim "${head}")
    list(APPEND GRANULAR_${kind}_CLAIMS "${claim}")
  endforeach()
endforeach()

add_subdirectory(model)
add_subdirectory(experiments)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
