// The coordinator fuzzer's stream (fuzz/coordinator/coordinator_stream.hpp) replayed in the
// unit tests: its seed corpus and every minimized finding in fuzz/coordinator/regressions
// must run without a violation; a few hand-written streams pin the cases the fuzzer starts
// from, and the trace checker is shown to catch what it claims to.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../../../fuzz/coordinator/coordinator_stream.hpp"

namespace fleet_fuzz_replay_test {

std::string lines(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const std::filesystem::path fuzz_dir = std::filesystem::path(HULK_TEST_DATA_DIR) / ".." / ".." / "fuzz" / "coordinator";

TEST(CoordinatorFuzzReplay, CorpusAndRegressionsRunClean) {
  std::size_t files = 0;
  for (const char* sub : {"corpus", "regressions"}) {
    const auto dir = fuzz_dir / sub;
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& f : std::filesystem::directory_iterator(dir)) {
      if (!f.is_regular_file() || f.path().filename().string().front() == '.') continue;
      const auto bytes = read_bytes(f.path());
      const auto bad = coordinator_stream::run(bytes).bad;
      EXPECT_TRUE(bad.empty()) << f.path() << ":\n" << lines(bad);
      ++files;
    }
  }
  EXPECT_GE(files, 5u) << "the seed corpus is in " << fuzz_dir;
}

// release(template 3: four perception agents, the whole fleet's, id 3); fail agent 0
// (perception); update: the mission can no longer be served and must be failed with a reason.
TEST(CoordinatorFuzzReplay, UnsatisfiableMissionFailsWithAReason) {
  const std::vector<std::uint8_t> s = {0, 3, 3, 2, 0, 1, 1, 1, 1};
  const auto r = coordinator_stream::run(s);
  EXPECT_TRUE(r.bad.empty()) << lines(r.bad);
  EXPECT_EQ(r.released, 1u);
  EXPECT_EQ(r.failed, 1u);
}

// Invalid events at every moment: failures of agents beyond the fleet and repeated ones,
// completions of tasks that are not executing or do not exist, invalid subtask ids, noise.
TEST(CoordinatorFuzzReplay, InvalidEventsAreIgnored) {
  const std::vector<std::uint8_t> s = {4, 7, 1, 2, 6, 3, 1, 0, 0, 2, 1, 1, 4, 0, 4, 4, 9, 0, 7, 4, 9,
                                       7, 8, 3, 3, 1, 1, 1, 6, 1, 1, 2, 0, 6, 4, 1, 1};
  const auto r = coordinator_stream::run(s);
  EXPECT_TRUE(r.bad.empty()) << lines(r.bad);
  EXPECT_GE(r.released, 1u);
  EXPECT_EQ(r.done + r.failed, r.released);
}

// Regression (fuzz/coordinator/regressions/plan_for_agent_reported_failed): release the
// together pair; update; agent 3, in a crew, is reported failed while the executor's state
// still says alive; the strategy then plans for its whole view. The coordinator forwarded
// that plan to the failed agent; it now drops plans for failed agents and non-members.
TEST(CoordinatorFuzzReplay, NoPlanForAnAgentReportedFailed) {
  const std::vector<std::uint8_t> s = {0, 128, 43, 1, 1, 3, 128, 6, 43, 1};
  const auto r = coordinator_stream::run(s);
  EXPECT_TRUE(r.bad.empty()) << lines(r.bad);
}

// Regression (fuzz/coordinator/regressions/together_pair_without_a_formable_team): release
// the together pair F(a & b) (a: two delivery agents, b: one grasping agent); agents 4, 1
// and 0 fail, leaving 2 {delivery, grasping} and 3 {perception, delivery}. Each task alone
// is within the fleet, so the planner names neither unassignable, but the pair needs agent 2
// in both subteams at once: no plan ever forms, and the mission stayed running for ever. It
// is failed now, with a reason, once nothing executes and the planner forms no subteam.
TEST(CoordinatorFuzzReplay, TogetherPairWithoutAFormableTeamFails) {
  const std::vector<std::uint8_t> s = {0, 44, 0, 122, 11, 251, 1, 2};
  const auto r = coordinator_stream::run(s);
  EXPECT_TRUE(r.bad.empty()) << lines(r.bad);
  EXPECT_EQ(r.released, 1u);
  EXPECT_EQ(r.failed, 1u);
}

TEST(CoordinatorFuzzReplay, TheTraceCheckCatchesViolations) {
  using kind = hulk::fleet::trace_record::kind;
  auto record = [](kind k, unsigned task, unsigned agent) {
    hulk::fleet::trace_record r;
    r.what = k;
    r.task = hulk::task_id{task};
    r.mission = hulk::mission_id{0u};
    r.agents = {hulk::agent_id{agent}};
    return r;
  };
  std::vector<std::string> bad;
  coordinator_stream::check_trace({record(kind::task_finished, 1, 0), record(kind::task_finished, 1, 0)}, bad);
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_NE(bad[0].find("finished twice"), std::string::npos);
  bad.clear();
  coordinator_stream::check_trace({record(kind::agent_failed, 0, 2), record(kind::local_plan, 1, 2)}, bad);
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_NE(bad[0].find("failed agent 2"), std::string::npos);
  bad.clear();
  coordinator_stream::check_trace({record(kind::task_failed, 1, 0)}, bad);
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_NE(bad[0].find("without a reason"), std::string::npos);
  bad.clear();
  coordinator_stream::check_trace({record(kind::task_finished, 1, 0), record(kind::task_started, 1, 0)}, bad);
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_NE(bad[0].find("started after it finished"), std::string::npos);
}

}  // namespace fleet_fuzz_replay_test
