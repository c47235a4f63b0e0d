// libFuzzer target: the scenario parser (TOML through toml++, then every key checked). Bad input
// must be an InputError with a position, never a crash or another exception.
#include <cstdint>
#include <string_view>

#include "ontoplan/base/diagnostic.hpp"
#include "ontoplan/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    auto scenario = ontoplan::sim::parseScenario(text, "fuzz.toml");
    (void)scenario;
  } catch (const ontoplan::base::InputError& e) {
    if (e.diagnostics().empty()) __builtin_trap();
  }
  return 0;
}
