cmake_minimum_required(VERSION 3.25)
project(strad VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(embree 3 REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(tinyobjloader REQUIRED)  # no version: its version string "2rc10" fails any request
find_package(TBB REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)  # the animated PNG writer's deflate and CRC (libpng has no APNG)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# GCC 12 warns of overlapping memcpy in std::string concatenation at -O3, a false positive
# (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

# The scene fuzzer's build (scripts/fuzz.sh, with clang): every library instrumented for
# libFuzzer and checked by ASan and UBSan, which stop at the first fault.
option(STRAD_FUZZ "Build the libFuzzer scene fuzzer with ASan and UBSan (clang)" OFF)
if(STRAD_FUZZ)
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# strad_add_layer(NAME DIR): a static library of DIR's .cpp files, one concept per .h/.cpp pair
# (the glob only saves listing every file twice). Headers are included from the repository
# root ("solver/hr/hierarchy.h").
function(strad_add_layer name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  add_library(${name} STATIC ${sources} ${ARGN})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  strad_layer_folder(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
endfunction()

# The layering as the build links it, for the check that no file includes a header of a layer
# it does not link (scripts/check_layering.py, run by ctest): each target with a folder of its
# own is a layer; ${CMAKE_BINARY_DIR}/layers.txt lists each layer's folder with the folders it
# may include from, its own and those of every layer it links, directly or through others.
function(strad_layer_folder target folder)
  file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR} ${folder})
  set_target_properties(${target} PROPERTIES STRAD_LAYER_FOLDER ${relative})
  set_property(GLOBAL APPEND PROPERTY STRAD_LAYERS ${target})
endfunction()

function(strad_linked_folders target result)
  get_target_property(folders ${target} STRAD_LAYER_FOLDER)
  get_target_property(libraries ${target} LINK_LIBRARIES)
  foreach(library IN LISTS libraries)
    if(TARGET ${library})
      get_target_property(folder ${library} STRAD_LAYER_FOLDER)
      if(folder)
        strad_linked_folders(${library} below)
        list(APPEND folders ${below})
      endif()
    endif()
  endforeach()
  list(REMOVE_DUPLICATES folders)
  set(${result} ${folders} PARENT_SCOPE)
endfunction()

function(strad_write_layers)
  get_property(layers GLOBAL PROPERTY STRAD_LAYERS)
  set(text "")
  foreach(layer IN LISTS layers)
    get_target_property(folder ${layer} STRAD_LAYER_FOLDER)
    strad_linked_folders(${layer} allowed)
    list(JOIN allowed " " allowed)
    string(APPEND text "${folder}: ${allowed}\n")
  endforeach()
  file(WRITE ${CMAKE_BINARY_DIR}/layers.txt "${text}")
endfunction()

add_subdirectory(solver)

strad_add_layer(strad_baseline baseline)
target_link_libraries(strad_baseline PUBLIC strad_hr)

file(GLOB STRAD_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(strad ${STRAD_CLI_SOURCES})
target_link_libraries(strad PRIVATE strad_baseline strad_render strad_report)
strad_layer_folder(strad ${PROJECT_SOURCE_DIR}/cli)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

option(STRAD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
if(STRAD_BENCHMARKS)
  add_subdirectory(bench)
endif()

strad_write_layers()
