find_package(Catch2 2 REQUIRED)
include(Catch)

file(GLOB STRAD_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(strad_tests test_main.cpp ${STRAD_TEST_SOURCES})
target_link_libraries(strad_tests PRIVATE strad_baseline strad_render strad_report Catch2::Catch2
                      ZLIB::ZLIB)
target_compile_definitions(strad_tests PRIVATE STRAD_BINARY="$<TARGET_FILE:strad>"
                           STRAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(strad_tests strad)
strad_layer_folder(strad_tests ${CMAKE_CURRENT_SOURCE_DIR})
# -w NoTests: a test whose name ctest passes on mangled (a ";" splits it) fails instead of
# passing with nothing run.
catch_discover_tests(strad_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} EXTRA_ARGS -w NoTests)

add_subdirectory(fuzz)
# The Snakemake workflow, in temporary directories (tests/workflow_test.sh).
foreach(check dry-run sweep)
  add_test(NAME "workflow: ${check}"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/workflow_test.sh ${check} ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:strad>)
endforeach()
# Regression tracking: a tiny sweep's errors and work (form factors, shadow rays, links)
# against the committed one (scripts/regression.sh, tests/data/regression/).
add_test(NAME "regression: a tiny sweep's errors and work against the committed one"
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/regression.sh check $<TARGET_FILE:strad>)
# scripts/paper_report on hand-written reports (tests/data/paper_report/), with Debian's python3.
add_test(NAME "paper_report: paper.md from fixture reports"
         COMMAND /usr/bin/python3 -m unittest -v paper_report_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})

# scripts/scenegen's closed forms against catalogue values and exact identities, its Monte Carlo
# estimate against the closed form, and scenes/ against what scripts/make_scenes.py writes.
add_test(NAME "scenegen: closed forms, Monte Carlo and the committed scenes"
         COMMAND /usr/bin/python3 -m unittest -v scenegen_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})

# The layering (the top-level CMakeLists.txt writes layers.txt): no upward or sideways include;
# and the check itself, on a tree made to break it.
add_test(NAME "layering: no file includes a header of a layer it does not link"
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_layering.py
                 ${CMAKE_BINARY_DIR}/layers.txt ${PROJECT_SOURCE_DIR})
add_test(NAME "layering: the check fails on an upward include"
         COMMAND /usr/bin/python3 -m unittest -v check_layering_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
