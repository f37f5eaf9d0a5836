# The engine benchmark (make bench): a table of speeds on the paper's scenes.
add_executable(engine_bench engine_bench.cpp memory_latency.cpp)
target_link_libraries(engine_bench PRIVATE granular_model granular_reference CLI11::CLI11)
target_compile_definitions(engine_bench PRIVATE GRANULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The calibration table of the wavelength-aware pattern classifier (model/observe/pattern.hpp).
add_executable(pattern_calibration pattern_calibration.cpp)
target_link_libraries(pattern_calibration PRIVATE granular_model CLI11::CLI11)
