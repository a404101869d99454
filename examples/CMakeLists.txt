# Leeway's examples: a project of its own, built against an installed Leeway
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<leeway prefix>
#   cmake --build build-examples && ctest --test-dir build-examples --output-on-failure
# Each example checks its own outcome and exits non-zero when the check fails.
cmake_minimum_required(VERSION 3.20)
project(leeway_examples CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(leeway REQUIRED)
enable_testing()

# A user's own PID heading hold, with a tack, stepping the simulator.
add_executable(pid_tack pid_tack/main.cpp)
target_link_libraries(pid_tack PRIVATE leeway::leeway)
add_test(NAME pid_tack COMMAND pid_tack)

# A scenario file with a sail polar of one's own, against the built-in sail.
add_executable(own_polar own_polar/main.cpp)
target_link_libraries(own_polar PRIVATE leeway::leeway)
add_test(NAME own_polar COMMAND own_polar ${CMAKE_CURRENT_SOURCE_DIR}/own_polar/own_polar.toml)

# The forces part by part, from an observer.
add_executable(forces_observer forces_observer/main.cpp)
target_link_libraries(forces_observer PRIVATE leeway::leeway)
add_test(NAME forces_observer COMMAND forces_observer)
