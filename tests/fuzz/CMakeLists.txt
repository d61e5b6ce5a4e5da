# The fuzzers: scenes (scene_fuzz_target.cpp: load, solve, report, render) and the documents
# strad reads back (report_fuzz_target.cpp: reports, sweeps and references, compared with
# themselves). Every build replays their seeds through ctest; with -DSTRAD_FUZZ=ON (clang, every
# library under ASan and UBSan: scripts/fuzz.sh) each is also a libFuzzer binary,
# strad_fuzz_scene and strad_fuzz_reports.
# tests/support.h (temporary folders, files) names the program and the sources.
set(STRAD_TEST_DEFINITIONS STRAD_BINARY="$<TARGET_FILE:strad>" STRAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# strad_add_fuzzer(NAME SOURCE SEEDS TEST_NAME): the target library, its replay of SEEDS as a
# ctest, and under STRAD_FUZZ the libFuzzer binary strad_fuzz_NAME.
function(strad_add_fuzzer name source seeds test_name)
  add_library(strad_fuzz_${name}_target STATIC ${source})
  target_link_libraries(strad_fuzz_${name}_target PUBLIC strad_baseline strad_render strad_report)
  target_compile_definitions(strad_fuzz_${name}_target PUBLIC ${STRAD_TEST_DEFINITIONS})
  add_executable(strad_fuzz_replay_${name} replay_main.cpp)
  target_link_libraries(strad_fuzz_replay_${name} PRIVATE strad_fuzz_${name}_target)
  file(GLOB seed_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${seeds}/*)
  add_test(NAME "${test_name}" COMMAND strad_fuzz_replay_${name} ${seed_files})
  if(STRAD_FUZZ)
    add_executable(strad_fuzz_${name} ${source})
    target_link_libraries(strad_fuzz_${name} PRIVATE strad_baseline strad_render strad_report)
    target_compile_definitions(strad_fuzz_${name} PRIVATE ${STRAD_TEST_DEFINITIONS})
    target_link_options(strad_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endfunction()

strad_add_fuzzer(scene scene_fuzz_target.cpp seeds
                 "fuzz: every seed loads or is refused, and solves or stops at a limit, without a crash")
strad_add_fuzzer(reports report_fuzz_target.cpp report_seeds
                 "fuzz: every report, sweep and reference seed reads or is refused, without a crash")
