# The solver's layers, each a library that links only those below it; third-party libraries are
# PRIVATE where no header of the layer needs them, and ctest checks that no file includes a
# header of a layer its own does not link (README: "Layers").
#   util      geometry, sampling, hashing, JSON cursor, atomic files, parallel loops, GMRES, timing
#   scene     the scene format and loader, motion, placement
#   accel     Embree: visibility between surfaces, shafts, motion volumes, primary rays
#   hr        elements, links, hierarchy, form factors, oracles, the solver, SolveSetup and the
#             settings resolved per mode
#   analysis  evaluation grid, radiosity lookup, differences, link lifetimes, the error against a
#             reference, Pareto fronts
#   render    camera, renderer, images
#   report    the report schema, writing, reading and comparison, run information, references and
#             sweeps

strad_add_layer(strad_util util)
target_link_libraries(strad_util PUBLIC glm::glm nlohmann_json::nlohmann_json PRIVATE TBB::tbb)
target_compile_definitions(strad_util PUBLIC GLM_FORCE_XYZW_ONLY)

strad_add_layer(strad_scene scene)
target_link_libraries(strad_scene PUBLIC strad_util PRIVATE tinyobjloader::tinyobjloader)

strad_add_layer(strad_accel accel)
target_link_libraries(strad_accel PUBLIC strad_scene PRIVATE embree)

strad_add_layer(strad_hr hr)
target_link_libraries(strad_hr PUBLIC strad_accel)

strad_add_layer(strad_analysis analysis)
target_link_libraries(strad_analysis PUBLIC strad_hr)

strad_add_layer(strad_render render)
target_link_libraries(strad_render PUBLIC strad_analysis PRIVATE PNG::PNG ZLIB::ZLIB)

# The commit is recorded at build time: the generated file is rewritten when HEAD changes.
set(STRAD_BUILD_COMMIT ${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp)
add_custom_target(strad_build_commit
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                          -DOUTPUT=${STRAD_BUILD_COMMIT}
                          -P ${PROJECT_SOURCE_DIR}/cmake/write_build_commit.cmake
                  BYPRODUCTS ${STRAD_BUILD_COMMIT}
                  COMMENT "Recording the git commit")
strad_add_layer(strad_report report ${STRAD_BUILD_COMMIT})
add_dependencies(strad_report strad_build_commit)
target_link_libraries(strad_report PUBLIC strad_analysis)
