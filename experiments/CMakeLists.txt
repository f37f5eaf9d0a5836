# One small driver per claim, plus the general runner.
add_executable(granular granular.cpp)
target_link_libraries(granular PRIVATE granular_model CLI11::CLI11)
