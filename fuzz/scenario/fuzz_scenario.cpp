// libFuzzer target: the examples' scenario JSON reader (hulk::scenario::parse_scenario:
// nlohmann/json with duplicate-key tracking, the strict schema reader, then
// hulk::scenario::validate) on arbitrary bytes.
//
// The reader's documented failure is hulk::invalid_argument; any other exception escapes
// and aborts. For a scenario that reads, nothing more expensive than validation runs: it is
// validated again, written back (write_scenario) and read back, and must come back equal
// (abort otherwise).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "hulk/core/error.hpp"
#include "hulk/scenario/scenario.hpp"
#include "hulk/scenario/validate.hpp"
#include "scenario_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  hulk::scenario::scenario s;
  try {
    s = hulk::scenario::parse_scenario(text, "input");
  } catch (const hulk::invalid_argument& e) {
    // The message is one line, free of control characters, that starts with the name given
    // for the input.
    const std::string_view what = e.what();
    bool printable = true;
    for (const char c : what)
      printable = printable && static_cast<unsigned char>(c) >= 0x20 && c != 0x7f;
    if (what.rfind("input: ", 0) != 0 || !printable) {
      std::fprintf(stderr, "fuzz_scenario: a malformed message: %s\n", e.what());
      std::abort();
    }
    return 0;
  }
  hulk::scenario::validate(s);  // throws (and so aborts) if the reader let a problem through
  const std::string written = hulk::scenario::to_json(s);
  if (!(hulk::scenario::parse_scenario(written) == s)) {
    std::fprintf(stderr, "fuzz_scenario: writing and reading back changed the scenario\n");
    std::abort();
  }
  return 0;
}
