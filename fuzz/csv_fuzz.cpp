// libFuzzer harness: the CSV reader of data/ and the foil polar built from it,
// core::parse_csv(text, "fuzz") then foil::FoilTable::from_csv, with a few lookups.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_common.hpp"
#include "leeway/core/csv_table.hpp"
#include "leeway/foil/foil_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  leeway::fuzz::expect_only_input_errors([&] {
    const auto csv = leeway::core::parse_csv(text, "fuzz");
    const auto table = leeway::foil::FoilTable::from_csv(csv);
    // A table that was accepted must answer lookups at any angle and Reynolds number.
    for (double alpha : {-7.0, -3.2, -1.0, 0.0, 0.3, 1.5, 3.14159, 10.0}) {
      for (double re : {1.0, 1e5, 1e6, 1e9}) {
        const auto c = table.at(alpha, re);
        if (!std::isfinite(c.cl) || !std::isfinite(c.cd)) {
          std::fprintf(stderr, "leeway fuzz: accepted table gives a non-finite coefficient\n");
          std::abort();
        }
      }
    }
  });
  return 0;
}
