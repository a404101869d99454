cmake_minimum_required(VERSION 3.20)
project(leeway VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(LEEWAY_BUILD_TESTS "Build the unit tests" ON)
option(LEEWAY_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
# The simulation checks its state for NaN itself; math functions need not set errno, which lets
# the compiler merge sin/cos pairs and reuse repeated calls.
add_compile_options(-fno-math-errno)

# Data files (foil tables, hull data, boat presets, built-in scenarios) are compiled into the
# library so the binary runs from any folder.
file(GLOB_RECURSE LEEWAY_DATA_FILES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/data/*.csv ${CMAKE_SOURCE_DIR}/data/*.toml ${CMAKE_SOURCE_DIR}/scenarios/*.toml)
set(LEEWAY_EMBEDDED_CPP ${CMAKE_BINARY_DIR}/generated/embedded_files.cpp)
string(REPLACE ";" "|" LEEWAY_DATA_FILES_ARG "${LEEWAY_DATA_FILES}")
add_custom_command(
  OUTPUT ${LEEWAY_EMBEDDED_CPP}
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -DOUT=${LEEWAY_EMBEDDED_CPP}
          "-DFILES=${LEEWAY_DATA_FILES_ARG}" -P ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${LEEWAY_DATA_FILES} ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding data/ and scenarios/"
  VERBATIM)

file(GLOB_RECURSE LEEWAY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/leeway/*.cpp)
add_library(leeway_lib STATIC ${LEEWAY_SOURCES} ${LEEWAY_EMBEDDED_CPP})
target_include_directories(leeway_lib PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_definitions(leeway_lib PUBLIC LEEWAY_VERSION="${PROJECT_VERSION}")
target_link_libraries(leeway_lib PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
                                        tomlplusplus::tomlplusplus Threads::Threads)

add_executable(leeway apps/leeway/main.cpp)
target_link_libraries(leeway PRIVATE leeway_lib CLI11::CLI11)

if(LEEWAY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LEEWAY_BUILD_BENCH)
  add_subdirectory(bench)
endif()
