# The version lives in VERSION; CITATION.cff repeats it in its `version:` line.
# This script fails when the two differ, so that a release cannot cite a
# version other than the one it builds. Run by CTest (test citation_version):
#
#   cmake -DSOURCE_DIR=<repository> -P tests/check_version.cmake
if(NOT DEFINED SOURCE_DIR)
  message(FATAL_ERROR "check_version: pass -DSOURCE_DIR=<the repository's folder>")
endif()
foreach(file VERSION CITATION.cff)
  if(NOT EXISTS "${SOURCE_DIR}/${file}")
    message(FATAL_ERROR "check_version: ${SOURCE_DIR}/${file} is missing")
  endif()
endforeach()

file(READ "${SOURCE_DIR}/VERSION" version)
string(STRIP "${version}" version)
if(version STREQUAL "")
  message(FATAL_ERROR "check_version: ${SOURCE_DIR}/VERSION is empty")
endif()

# The top-level `version:` key (no indentation), its value with any quotes and
# trailing comment removed.
file(STRINGS "${SOURCE_DIR}/CITATION.cff" lines REGEX "^version:")
list(LENGTH lines count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "check_version: ${SOURCE_DIR}/CITATION.cff has ${count} top-level `version:` lines, not 1")
endif()
string(REGEX REPLACE "^version:[ \t]*" "" cited "${lines}")
string(REGEX REPLACE "[ \t]+#.*$" "" cited "${cited}")
string(STRIP "${cited}" cited)
string(REGEX REPLACE "^\"(.*)\"$" "\\1" cited "${cited}")
string(REGEX REPLACE "^'(.*)'$" "\\1" cited "${cited}")

if(NOT cited STREQUAL version)
  message(FATAL_ERROR "check_version: CITATION.cff says version \"${cited}\" but VERSION says \"${version}\"; "
                      "make them the same (VERSION is the one the build reads)")
endif()
message(STATUS "check_version: CITATION.cff and VERSION agree on ${version}")
