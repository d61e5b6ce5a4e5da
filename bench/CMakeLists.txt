find_package(benchmark REQUIRED)

file(GLOB STRAD_MICRO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(strad_micro ${STRAD_MICRO_SOURCES})
target_link_libraries(strad_micro PRIVATE strad_baseline benchmark::benchmark_main)
strad_layer_folder(strad_micro ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(strad_micro PRIVATE STRAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
