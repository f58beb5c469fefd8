// scenario::validate: a generated scenario passes, and each kind of bad field is reported
// with its path (the JSON path) and what is wrong.
#include <hulk/scenario.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

namespace validate_test {

using hulk::scenario::scenario;

scenario small() {
  hulk::scenario::generator_options o;
  o.agents = 8;
  o.missions = 2;
  o.min_instances = o.max_instances = 2;
  o.together_probability = 0.0;
  o.seed = 2;
  return hulk::scenario::generate(o);
}

/// The message `validate` throws after `change`, or "" when it accepts.
std::string error_after(const std::function<void(scenario&)>& change) {
  scenario s = small();
  change(s);
  try {
    hulk::scenario::validate(s);
  } catch (const hulk::invalid_argument& e) {
    return e.what();
  }
  return {};
}

bool starts_with(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

}  // namespace validate_test

using namespace validate_test;

#define EXPECT_REPORTS(change, prefix)                                   \
  do {                                                                   \
    const std::string message = error_after(change);                     \
    EXPECT_TRUE(starts_with(message, prefix)) << "message: " << message; \
  } while (false)

TEST(ScenarioValidate, GeneratedScenariosPass) {
  EXPECT_NO_THROW(hulk::scenario::validate(small()));
  EXPECT_NO_THROW(hulk::scenario::validate(hulk::scenario::generate({})));
}

TEST(ScenarioValidate, SubtaskFields) {
  EXPECT_REPORTS([](scenario& s) { s.missions[1].tasks[0].subtasks[3].required = 0; },
                 "missions[1].tasks[0].subtasks[3].required: must be >= 1");
  EXPECT_REPORTS([](scenario& s) { s.missions[0].tasks[2].subtasks[0].action = "flying"; },
                 "missions[0].tasks[2].subtasks[0].action: unknown action 'flying'");
  EXPECT_REPORTS(
      [](scenario& s) {
        auto& t = s.missions[0].tasks[1];
        t.subtasks[2].location = t.center + Eigen::Vector2d(t.radius + 0.5, 0.0);
      },
      "missions[0].tasks[1].subtasks[2].location: (");
  EXPECT_REPORTS(
      [](scenario& s) {
        s.missions[0].tasks[1].subtasks[2].location.x() = std::numeric_limits<double>::quiet_NaN();
      },
      "missions[0].tasks[1].subtasks[2].location: must be a finite point");
  EXPECT_REPORTS([](scenario& s) { s.missions[1].tasks[3].subtasks.clear(); },
                 "missions[1].tasks[3].subtasks: must hold at least one subtask");
}

TEST(ScenarioValidate, TaskFields) {
  EXPECT_REPORTS([](scenario& s) { s.missions[0].tasks[1].center = Eigen::Vector2d(1.0, 12.0); },
                 "missions[0].tasks[1].center: the region (center (1, 12), radius 3) does not lie "
                 "inside the 30 x 25 map");
  EXPECT_REPORTS([](scenario& s) { s.missions[0].tasks[0].radius = 0.0; },
                 "missions[0].tasks[0].radius: must be > 0");
  EXPECT_REPORTS([](scenario& s) { s.missions[0].tasks[0].label.clear(); },
                 "missions[0].tasks[0].label: must not be empty");
  EXPECT_REPORTS([](scenario& s) { s.missions[0].tasks[0].name = "Del-1"; },
                 "missions[0].tasks[0].name: 'Del-1' is not a proposition name");
  EXPECT_REPORTS([](scenario& s) { s.missions[0].tasks[0].name = "true"; },
                 "missions[0].tasks[0].name: 'true' is not a proposition name");
}

TEST(ScenarioValidate, TaskNamesAndFormulas) {
  // A name used twice in the scenario (also in the second mission's formula).
  EXPECT_REPORTS(
      [](scenario& s) {
        s.missions[1].tasks[0].name = "del_1";
        s.missions[1].formula = "F del_1 & F surv_3 & F cap_3 & F del_4 & F surv_4 & F cap_4";
      },
      "missions[1].tasks[0].name: 'del_1' is also the name of missions[0].tasks[0]");
  EXPECT_REPORTS(
      [](scenario& s) { s.missions[0].formula = "F del_1 & F surv_1 & F cap_1 & F del_2"; },
      "missions[0].tasks[4].name: 'surv_2' is not a proposition of the mission's formula");
  EXPECT_REPORTS([](scenario& s) { s.missions[1].formula.append(" & F ghost"); },
                 "missions[1].formula: proposition 'ghost' names no task of this mission");
  EXPECT_REPORTS([](scenario& s) { s.missions[0].formula = "F (del_1"; },
                 "missions[0].formula: column 9: expected ')'");
  EXPECT_REPORTS([](scenario& s) { s.missions[1].formula.append(" & G del_3"); },
                 "missions[1].formula: column");
  EXPECT_TRUE(error_after([](scenario& s) {
                s.missions[1].formula.append(" & G del_3");
              }).find("not syntactically co-safe") != std::string::npos);
  EXPECT_REPORTS([](scenario& s) { s.missions[1].tasks.clear(); },
                 "missions[1].tasks: must hold at least one task");
}

TEST(ScenarioValidate, MissionFields) {
  EXPECT_REPORTS([](scenario& s) { s.missions[1].release = -1.0; },
                 "missions[1].release: must be >= 0, not -1");
  EXPECT_REPORTS([](scenario& s) { s.missions[1].name = s.missions[0].name; },
                 "missions[1].name: 'mission_1' is also missions[0]");
  EXPECT_REPORTS([](scenario& s) { s.missions.clear(); },
                 "missions: must hold at least one mission");
  EXPECT_TRUE(error_after([](scenario& s) { s.missions[1].release.reset(); }).empty())
      << "a release may be left to the distribution";
}

TEST(ScenarioValidate, FleetAndBases) {
  EXPECT_REPORTS([](scenario& s) { s.fleet[1].speed = 0.0; }, "fleet[1].speed: must be > 0, not 0");
  EXPECT_REPORTS([](scenario& s) { s.fleet[0].count = 0; }, "fleet[0].count: must be >= 1");
  EXPECT_REPORTS([](scenario& s) { s.fleet[2].actions.push_back("swimming"); },
                 "fleet[2].actions[2]: unknown action 'swimming'");
  EXPECT_REPORTS([](scenario& s) { s.fleet[2].actions.push_back("delivery"); },
                 "fleet[2].actions[2]: 'delivery' is also fleet[2].actions[0]");
  EXPECT_REPORTS([](scenario& s) { s.fleet[2].name = "A"; }, "fleet[2].name: 'A' is also fleet[0]");
  EXPECT_REPORTS([](scenario& s) { s.fleet.clear(); }, "fleet: must hold at least one agent type");
  EXPECT_REPORTS([](scenario& s) { s.bases[1] = Eigen::Vector2d(31.0, 2.0); },
                 "bases[1]: (31, 2) lies outside the 30 x 25 map");
  EXPECT_REPORTS([](scenario& s) { s.bases.clear(); }, "bases: must hold at least one base");
}

TEST(ScenarioValidate, ActionsWorldReleasesMethod) {
  EXPECT_REPORTS([](scenario& s) { s.name.clear(); }, "name: must not be empty");
  EXPECT_REPORTS([](scenario& s) { s.actions[2] = "perception"; },
                 "actions[2]: 'perception' is also actions[0]");
  EXPECT_REPORTS([](scenario& s) { s.base_durations.pop_back(); },
                 "base_durations: has 2 entries for 3 actions");
  EXPECT_REPORTS([](scenario& s) { s.base_durations[1] = -3.0; },
                 "base_durations[1]: must be > 0, not -3");
  EXPECT_REPORTS([](scenario& s) { s.duration_floor = 1.5; },
                 "duration_floor: must lie in [0, 1], not 1.5");
  EXPECT_REPORTS([](scenario& s) { s.world.dt = 0.0; }, "world.dt: must be > 0");
  EXPECT_REPORTS([](scenario& s) { s.world.width = std::numeric_limits<double>::infinity(); },
                 "world.width: must be a finite number");
  EXPECT_REPORTS([](scenario& s) { s.releases.sd = -1.0; }, "releases.sd: must be >= 0");
  EXPECT_REPORTS([](scenario& s) { s.method.horizon = 0; }, "method.horizon: must be >= 1");
  EXPECT_REPORTS([](scenario& s) { s.method.alpha = 2.0; }, "method.alpha: must lie in [0, 1]");
  EXPECT_REPORTS([](scenario& s) { s.method.failure_window = 0.0; },
                 "method.failure_window: must be > 0");
}

TEST(ScenarioValidate, ToleranceIsAnOption) {
  scenario s = small();
  auto& t = s.missions[0].tasks[0];
  t.subtasks[0].location = t.center + Eigen::Vector2d(t.radius + 1e-6, 0.0);
  EXPECT_THROW(hulk::scenario::validate(s), hulk::invalid_argument);
  EXPECT_NO_THROW(hulk::scenario::validate(s, {.tolerance = 1e-5}));
}
