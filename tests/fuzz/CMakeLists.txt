# libFuzzer harnesses of the input loaders (docs/robustness.md). Clang only; configured by
# tests/fuzz/build_and_run.sh. The engine itself must be compiled with
# -fsanitize=fuzzer-no-link,address,undefined (the script passes them in CMAKE_CXX_FLAGS, so
# they reach every target); only the harnesses link the libFuzzer driver (-fsanitize=fuzzer).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "EWHFLEX_BUILD_FUZZ needs clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}. "
                      "Use tests/fuzz/build_and_run.sh.")
endif()

foreach(harness csv_table scenario load_inputs)
  add_executable(fuzz_${harness} ${CMAKE_CURRENT_LIST_DIR}/fuzz_${harness}.cpp)
  target_link_libraries(fuzz_${harness} PRIVATE ewhflex_engine)
  target_compile_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
