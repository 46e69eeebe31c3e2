# libFuzzer targets, built with clang when PARKRL_FUZZ is on:
# tools/fuzz.sh configures build-fuzz/ and runs them on tests/fuzz/corpus/.
foreach(target sumo_readers spec_yaml scenario_json)
  add_executable(fuzz_${target} ${target}_fuzz.cpp)
  target_link_libraries(fuzz_${target} PRIVATE parkrl_scenario parkrl_sumo)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The checkpoint readers alone (run I/O), without the trainer's environment and physics.
add_executable(fuzz_checkpoint checkpoint_fuzz.cpp)
target_link_libraries(fuzz_checkpoint PRIVATE parkrl_run_io)
target_link_options(fuzz_checkpoint PRIVATE -fsanitize=fuzzer)
# The run file and curriculum readers (the trainer library: its env and
# physics are linked, not called).
add_executable(fuzz_run_file run_file_fuzz.cpp)
target_link_libraries(fuzz_run_file PRIVATE parkrl_trainer)
target_link_options(fuzz_run_file PRIVATE -fsanitize=fuzzer)
# The command line's parsing and flag checks (the CLI library: the commands
# are built, not run).
add_executable(fuzz_cli_flags cli_flags_fuzz.cpp)
target_link_libraries(fuzz_cli_flags PRIVATE parkrl_cli_lib CLI11::CLI11)
target_link_options(fuzz_cli_flags PRIVATE -fsanitize=fuzzer)
