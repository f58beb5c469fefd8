// libFuzzer target: the online coordinator (hulk::fleet::coordinator) on an arbitrary stream
// of releases, clock steps, agent failures, subtask completions and detections, local
// strategy verdicts (complete, infeasible, new plans) and malformed events, over a fixed
// fleet of five agents and a few small missions (coordinator_stream.hpp decodes the bytes
// and checks the invariants). A violated invariant, an exception out of the coordinator or
// a mission still running after the stream drained aborts with the list of violations.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <vector>

#include "coordinator_stream.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> bad = coordinator_stream::run(std::span<const std::uint8_t>(data, size)).bad;
  if (bad.empty()) return 0;
  for (const std::string& s : bad) std::fprintf(stderr, "fuzz_coordinator: %s\n", s.c_str());
  std::abort();
}
