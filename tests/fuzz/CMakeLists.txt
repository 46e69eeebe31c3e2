# libFuzzer targets (issue 16), built with clang when PARKRL_FUZZ is on:
# tools/fuzz.sh configures build-fuzz/ and runs them on tests/fuzz/corpus/.
foreach(target sumo_readers spec_yaml scenario_json)
  add_executable(fuzz_${target} ${target}_fuzz.cpp)
  target_link_libraries(fuzz_${target} PRIVATE parkrl_scenario parkrl_sumo)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The checkpoint readers alone, without the trainer's environment and physics.
add_executable(fuzz_checkpoint checkpoint_fuzz.cpp
  ${PROJECT_SOURCE_DIR}/trainer/checkpoint.cpp ${PROJECT_SOURCE_DIR}/trainer/safetensors.cpp)
target_include_directories(fuzz_checkpoint PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_checkpoint PRIVATE parkrl_core nlohmann_json::nlohmann_json Boost::headers)
target_link_options(fuzz_checkpoint PRIVATE -fsanitize=fuzzer)
