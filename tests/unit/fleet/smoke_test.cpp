#include <gtest/gtest.h>

#include <hulk/fleet.hpp>
#include <hulk/sim.hpp>

#include <iostream>

namespace fleet_smoke {

using world_t = hulk::sim::world<>;

struct executor {
  world_t& w;
  std::span<const hulk::sim::world_event> last{};
  using problem_type = world_t::problem_type;
  using buffers_type = world_t::buffers_type;
  [[nodiscard]] hulk::time_point now() const { return w.now(); }
  [[nodiscard]] problem_type view(hulk::task_id t, std::span<const hulk::agent_id> m, buffers_type& b,
                                  hulk::time_point nb) const {
    return w.view(t, m, b, nb);
  }
  [[nodiscard]] auto state(hulk::agent_id a) const { return w.state(a); }
  [[nodiscard]] std::span<const hulk::sim::world_event> events() const { return last; }
};
static_assert(hulk::fleet::FleetExecutor<executor>);

struct recorder {
  std::vector<hulk::fleet::trace_record> records;
  void on_trace(const hulk::fleet::trace_record& r) { records.push_back(r); }
};

TEST(FleetSmoke, OneMissionRunsToTheEnd) {
  world_t w;
  std::vector<hulk::agent_id> ids;
  const hulk::capability_set A{hulk::action_id{0u}, hulk::action_id{1u}}, B{hulk::action_id{0u}, hulk::action_id{2u}},
      C{hulk::action_id{1u}, hulk::action_id{2u}};
  for (int i = 0; i < 12; ++i) {
    const auto caps = i % 3 == 0 ? A : i % 3 == 1 ? B : C;
    ids.push_back(w.add_agent(i % 2 == 0 ? Eigen::Vector2d(3, 3) : Eigen::Vector2d(27, 22), 1.5, caps));
  }
  const hulk::saturating_duration eta({2.0, 3.0, 4.0});
  hulk::fleet::mission_release<> m;
  m.id = hulk::mission_id{0u};
  m.formula = "F(del & F surv) & (!cap U surv) & F cap";
  auto make = [&](std::string name, hulk::task_kind k, Eigen::Vector2d c, unsigned action, int n) {
    hulk::fleet::fleet_task<> t;
    t.name = std::move(name);
    t.kind = k;
    t.area.center = c;
    t.eta = eta;
    for (int j = 0; j < n; ++j) {
      const double ang = j * 1.3;
      t.subtasks.push_back({1 + static_cast<std::size_t>(j % 2), hulk::action_id{action}, c + Eigen::Vector2d(std::cos(ang), std::sin(ang))});
    }
    return t;
  };
  m.tasks = {make("del", hulk::task_kind::static_known, {8, 8}, 1, 4), make("surv", hulk::task_kind::static_unknown, {15, 12}, 0, 3),
             make("cap", hulk::task_kind::dynamic_known, {22, 16}, 2, 3)};
  hulk::fleet::coordinator<2, hulk::saturating_duration, hulk::straight_line_navigation, void, hulk::fleet::hulk_planner,
                           hulk::fleet::default_strategies<2>, recorder>
      co(ids);
  const auto rel = co.release(m, 0.0);
  ASSERT_EQ(rel.status, hulk::status::optimal) << rel.message;
  for (const auto& [name, id] : rel.tasks) {
    const auto& t = *std::find_if(m.tasks.begin(), m.tasks.end(), [&](const auto& x) { return x.name == name; });
    hulk::task_spec<2> spec;
    spec.name = t.name;
    spec.area = t.area;
    spec.kind = t.kind;
    spec.subtasks = t.subtasks;
    const auto wid = w.add_task(spec, t.eta);
    ASSERT_EQ(wid, id);
  }
  executor ex{w};
  for (int step = 0; step < 6000 && !co.all_missions_over(); ++step) {
    const auto cmd = co.update(ex);
    for (const auto& p : cmd.plans) w.set_plan(p.agent, p.entries);
    ex.last = w.step();
  }
  for (const auto& r : co.observer().records)
    std::cerr << hulk::fleet::to_string(r.what) << " t=" << r.time << " task=" << r.task << " team=" << r.team << " n=" << r.agents.size() << " " << r.text << "\n";
  ASSERT_TRUE(co.all_missions_over());
  EXPECT_TRUE(co.missions().begin()->second.accepted);
}

}  // namespace fleet_smoke
