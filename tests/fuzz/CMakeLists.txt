# libFuzzer targets of gnplab's readers of user files (tools/fuzz.sh builds and runs them with
# clang; seeds: tests/corpus/fuzz/TARGET and tests/corpus/malformed).
foreach(target scenario q_table gnp_individual trace_csv checkpoint)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE gnplab_scenario)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE GNPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
