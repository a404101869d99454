// libFuzzer harness: one --set override (the whole input, as one "dotted.key=value" string)
// applied to a fixed valid scenario, the built-in course_control.toml.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_common.hpp"
#include "leeway/core/embedded_files.hpp"
#include "leeway/io/scenario_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string_view base = leeway::core::embedded_file("scenarios/course_control.toml");
  const std::vector<std::string> overrides{std::string(reinterpret_cast<const char*>(data), size)};
  leeway::fuzz::expect_only_input_errors(
      [&] { (void)leeway::io::parse_scenario(base, "course_control.toml", overrides); });
  return 0;
}
