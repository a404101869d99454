find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per module folder keeps rebuilds small; every *_test.cpp in the folder joins.
file(GLOB LEEWAY_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${LEEWAY_TEST_DIRS})
  if(IS_DIRECTORY ${dir})
    get_filename_component(module ${dir} NAME)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*_test.cpp)
    if(sources)
      add_executable(${module}_tests ${sources})
      # The full library, and the header-only libraries that some tests use directly (the
      # library keeps its own private).
      target_link_libraries(${module}_tests PRIVATE leeway::leeway GTest::gtest_main
        fmt::fmt-header-only leeway_toml nlohmann_json::nlohmann_json)
      # tests/support/: helpers shared by the test folders (temporary folders, error messages)
      target_include_directories(${module}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      # LEEWAY_EXPECTED_VERSION: the version the tests expect from the CLI and summary.json, which take it
      # from the generated <leeway/version.hpp>.
      target_compile_definitions(${module}_tests PRIVATE
        LEEWAY_BINARY="$<TARGET_FILE:leeway>" LEEWAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
        LEEWAY_EXPECTED_VERSION="${PROJECT_VERSION}")
      add_dependencies(${module}_tests leeway)
      gtest_discover_tests(${module}_tests DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endforeach()
