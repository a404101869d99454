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
      target_link_libraries(${module}_tests PRIVATE leeway_lib GTest::gtest_main)
      target_compile_definitions(${module}_tests PRIVATE
        LEEWAY_BINARY="$<TARGET_FILE:leeway>" LEEWAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
      add_dependencies(${module}_tests leeway)
      gtest_discover_tests(${module}_tests DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endforeach()
