// libFuzzer harness: the scenario parser, io::parse_scenario(text, "fuzz"), on arbitrary text.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_common.hpp"
#include "leeway/io/scenario_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  leeway::fuzz::expect_only_input_errors([&] { (void)leeway::io::parse_scenario(text, "fuzz"); });
  return 0;
}
