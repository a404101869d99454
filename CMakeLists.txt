cmake_minimum_required(VERSION 3.20)
project(leeway VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The Python module links the static libraries into a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(LEEWAY_BUILD_TESTS "Build the unit tests" ON)
option(LEEWAY_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(LEEWAY_BUILD_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang only)" OFF)
option(LEEWAY_SANITIZE "Build everything with AddressSanitizer and UBSan" OFF)
# The Python module (python/); not under the sanitizers, whose runtime a Python interpreter
# would have to preload.
option(LEEWAY_BUILD_PYTHON "Build the Python module leeway (pybind11)" ON)
if(LEEWAY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
# GeographicLib (Debian libgeographiclib-dev): src/leeway/geo's local tangent plane. Its Debian
# package has a find module but no config file; the library is found by name so that the
# installed targets carry its absolute path and consumers need not find it.
find_path(LEEWAY_GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/LocalCartesian.hpp REQUIRED)
find_library(LEEWAY_GEOGRAPHICLIB_LIBRARY NAMES GeographicLib Geographic REQUIRED)

# FFTW (libfftw3-dev) synthesises the gusts; a C library without a CMake package, so found by
# hand. Linked PRIVATE to the static leeway_core, it reaches installed consumers as the plain
# library path in leeway::core's link interface.
find_path(LEEWAY_FFTW3_INCLUDE_DIR fftw3.h REQUIRED)
find_library(LEEWAY_FFTW3_LIBRARY NAMES fftw3 REQUIRED)

# The shared FFTW and GeographicLib reach every consumer of the libraries except one that links
# their archives itself and says so with the target property LEEWAY_LINKS_ARCHIVES (the static
# `leeway` command, below): a fully static link refuses a shared library on its command line.
set(LEEWAY_UNLESS_ARCHIVES "$<NOT:$<BOOL:$<TARGET_PROPERTY:LEEWAY_LINKS_ARCHIVES>>>")

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
# The simulation checks its state for NaN itself; math functions need not set errno, which lets
# the compiler merge sin/cos pairs and reuse repeated calls.
add_compile_options(-fno-math-errno)

# --- Private, header-only dependencies ----------------------------------------------------------
# fmt, toml++ and nlohmann-json are used inside the libraries only. They are linked PRIVATE and
# wrapped in $<BUILD_INTERFACE:...>, so the installed targets carry none of them: a program that
# links leeway::core or leeway::leeway needs neither their packages nor their libraries.
# fmt: header-only (Debian's libfmt-dev provides fmt::fmt-header-only), everywhere in the project.
# toml++: Debian ships it as a shared library; leeway_io compiles its implementation in instead
# (cmake/toml_implementation.cpp), and every other file sees it with TOML_HEADER_ONLY=0.
get_target_property(LEEWAY_TOML_INCLUDE_DIRS tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
add_library(leeway_toml INTERFACE)
target_include_directories(leeway_toml INTERFACE ${LEEWAY_TOML_INCLUDE_DIRS})
target_compile_definitions(leeway_toml INTERFACE TOML_HEADER_ONLY=0)

# --- Version: a generated header, <leeway/version.hpp> -------------------------------------------
set(LEEWAY_GENERATED_INCLUDE_DIR ${CMAKE_BINARY_DIR}/generated/include)
configure_file(${CMAKE_SOURCE_DIR}/src/leeway/version.hpp.in
               ${LEEWAY_GENERATED_INCLUDE_DIR}/leeway/version.hpp @ONLY)

# --- Embedded data -------------------------------------------------------------------------------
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

# --- Libraries, split by folder ------------------------------------------------------------------
# leeway_core (leeway::core): the physics, and the folders left of io in the house plan. It
# knows no file format. leeway_io (leeway::leeway): every other folder under src/leeway (io,
# report, study, and any new one until it is listed here), on top of leeway_core.
set(LEEWAY_CORE_DIRS core env foil boat actuator mission control sim builtin)
set(LEEWAY_CORE_SOURCES "")
foreach(dir IN LISTS LEEWAY_CORE_DIRS)
  file(GLOB_RECURSE dir_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/leeway/${dir}/*.cpp)
  list(APPEND LEEWAY_CORE_SOURCES ${dir_sources})
endforeach()
file(GLOB_RECURSE LEEWAY_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/leeway/*.cpp)
if(LEEWAY_CORE_SOURCES)
  list(REMOVE_ITEM LEEWAY_IO_SOURCES ${LEEWAY_CORE_SOURCES})
endif()

# Both libraries find their headers as "leeway/<module>/<name>.hpp": from src/ and the generated
# include folder while building, from <prefix>/include once installed.
function(leeway_library target export_name)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>
    $<BUILD_INTERFACE:${LEEWAY_GENERATED_INCLUDE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  add_library(leeway::${export_name} ALIAS ${target})
endfunction()

add_library(leeway_core STATIC ${LEEWAY_CORE_SOURCES} ${LEEWAY_EMBEDDED_CPP})
leeway_library(leeway_core core)
target_link_libraries(leeway_core
  PUBLIC Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:fmt::fmt-header-only> $<${LEEWAY_UNLESS_ARCHIVES}:${LEEWAY_FFTW3_LIBRARY}>)
target_include_directories(leeway_core PRIVATE ${LEEWAY_FFTW3_INCLUDE_DIR})

add_library(leeway_io STATIC ${LEEWAY_IO_SOURCES} ${CMAKE_SOURCE_DIR}/cmake/toml_implementation.cpp)
leeway_library(leeway_io leeway)
target_link_libraries(leeway_io
  PUBLIC leeway_core Threads::Threads
  PRIVATE $<BUILD_INTERFACE:fmt::fmt-header-only> $<BUILD_INTERFACE:leeway_toml>
          $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
          $<${LEEWAY_UNLESS_ARCHIVES}:${LEEWAY_GEOGRAPHICLIB_LIBRARY}>)
target_include_directories(leeway_io PRIVATE ${LEEWAY_GEOGRAPHICLIB_INCLUDE_DIR})

# --- The command line ----------------------------------------------------------------------------
add_executable(leeway apps/leeway/main.cpp apps/leeway/live_command.cpp
                      apps/leeway/polar_command.cpp apps/leeway/mission_command.cpp)
target_link_libraries(leeway PRIVATE leeway::leeway CLI11::CLI11 fmt::fmt-header-only
                                     nlohmann_json::nlohmann_json)
# A dynamically linked, position-independent start-up costs this machine's virtual CPU about 5 ms
# a process (symbol relocation against libstdc++, a page fault per page mapped): a third of a
# short run, and what a study of many `leeway run` processes pays each time. The command is linked
# fully statically (glibc too, hence no dynamic loader at all) and is not a PIE
# (docs/performance.md); the libraries, the installed package and the Python module are unchanged.
# Host names in `leeway live` are still resolved: static glibc has the `files` and `dns` sources
# of /etc/nsswitch.conf built in.
option(LEEWAY_STATIC_CLI "Link the leeway command statically (glibc, libstdc++, FFTW, GeographicLib)" ON)
if(LEEWAY_STATIC_CLI AND NOT LEEWAY_SANITIZE)
  find_library(LEEWAY_FFTW3_ARCHIVE NAMES libfftw3.a)
  find_library(LEEWAY_GEOGRAPHICLIB_ARCHIVE NAMES libGeographicLib.a)
  find_library(LEEWAY_LIBC_ARCHIVE NAMES libc.a)
  if(LEEWAY_FFTW3_ARCHIVE AND LEEWAY_GEOGRAPHICLIB_ARCHIVE AND LEEWAY_LIBC_ARCHIVE)
    # leeway_core again, then the archives, which resolve its symbols.
    set_target_properties(leeway PROPERTIES LEEWAY_LINKS_ARCHIVES ON POSITION_INDEPENDENT_CODE OFF)
    target_link_libraries(leeway PRIVATE leeway::core ${LEEWAY_FFTW3_ARCHIVE} ${LEEWAY_GEOGRAPHICLIB_ARCHIVE})
    target_link_options(leeway PRIVATE -static -no-pie)
  else()
    message(STATUS "leeway: no static glibc, FFTW or GeographicLib archive found; the command links them dynamically")
  endif()
endif()

# --- Install: libraries, headers, CLI, data, CMake package ---------------------------------------
set(LEEWAY_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/leeway)
set(LEEWAY_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/leeway)

install(TARGETS leeway_core leeway_io EXPORT leewayTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS leeway RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Every header under src/leeway, internal ones included (the API headers include some of them).
install(DIRECTORY ${CMAKE_SOURCE_DIR}/src/leeway DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp")
install(FILES ${LEEWAY_GENERATED_INCLUDE_DIR}/leeway/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/leeway)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/data ${CMAKE_SOURCE_DIR}/scenarios
  DESTINATION ${LEEWAY_INSTALL_DATADIR})

install(EXPORT leewayTargets NAMESPACE leeway:: DESTINATION ${LEEWAY_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/leewayConfig.cmake.in
  ${CMAKE_BINARY_DIR}/generated/leewayConfig.cmake
  INSTALL_DESTINATION ${LEEWAY_INSTALL_CMAKEDIR}
  PATH_VARS LEEWAY_INSTALL_DATADIR)
# 0.x: a minor version may break the API, so only the same major.minor is compatible.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/generated/leewayConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/generated/leewayConfig.cmake
              ${CMAKE_BINARY_DIR}/generated/leewayConfigVersion.cmake
  DESTINATION ${LEEWAY_INSTALL_CMAKEDIR})

if(LEEWAY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LEEWAY_BUILD_PYTHON AND NOT LEEWAY_SANITIZE)
  add_subdirectory(python)
endif()
if(LEEWAY_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(LEEWAY_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
