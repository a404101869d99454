# libFuzzer harnesses (LEEWAY_BUILD_FUZZ=ON; clang only). Configure a build folder of its own:
#   CXX=clang++ cmake -S . -B build-fuzz -DLEEWAY_BUILD_FUZZ=ON -DLEEWAY_BUILD_TESTS=OFF -DLEEWAY_BUILD_BENCH=OFF
# or just run scripts/fuzz.sh. The libraries are instrumented for coverage (fuzzer-no-link) and
# built with ASan and UBSan; the harnesses link libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "LEEWAY_BUILD_FUZZ needs clang (libFuzzer): configure with CXX=clang++ "
                      "(found ${CMAKE_CXX_COMPILER_ID})")
endif()

set(LEEWAY_FUZZ_SANITIZERS address,undefined)
set(LEEWAY_FUZZ_FLAGS -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
foreach(lib leeway_core leeway_io)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,${LEEWAY_FUZZ_SANITIZERS}
                                        ${LEEWAY_FUZZ_FLAGS})
endforeach()
# The CLI in this folder gets the sanitizer runtimes too, so that it links if built.
target_link_options(leeway PRIVATE -fsanitize=${LEEWAY_FUZZ_SANITIZERS})

foreach(harness scenario override csv)
  add_executable(fuzz_${harness} ${harness}_fuzz.cpp)
  target_link_libraries(fuzz_${harness} PRIVATE leeway::leeway)
  target_compile_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer,${LEEWAY_FUZZ_SANITIZERS}
                                                 ${LEEWAY_FUZZ_FLAGS})
  target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer,${LEEWAY_FUZZ_SANITIZERS})
endforeach()
add_custom_target(fuzz DEPENDS fuzz_scenario fuzz_override fuzz_csv)
