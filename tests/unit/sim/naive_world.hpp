#pragma once
// A brute-force reference of the world's rules (sim/world.hpp, rules 1 to 8) for
// straight-line motion: every rule loops over all agents for every subtask, tasks are found by
// id in a std::map, and nothing is indexed. Tests run it side by side with hulk::sim::world on
// the same calls and require the same events and states bit for bit. The arithmetic of motion
// and of the targets' random walk is written as in the world, so that both compute the same
// doubles.
#include <hulk/sim.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <vector>

namespace naive_world {

namespace co = hulk::coordinate;
namespace sim = hulk::sim;
using vec = Eigen::Vector2d;
using phase = co::subtask_phase;
using act = co::agent_activity;

struct task {
  hulk::task_id id{};
  hulk::region<2> area{};
  hulk::task_kind kind{};
  hulk::saturating_duration eta;
  std::vector<std::size_t> subtasks{};
  std::vector<std::size_t> known{};
};

class world {
 public:
  explicit world(sim::world_options o) : opt(o), rng(o.seed) {}

  hulk::agent_id add_agent(const vec& pos, double speed, hulk::capability_set caps) {
    sim::world_agent<2> a;
    a.id = hulk::agent_id{agents.size()};
    a.pos = pos;
    a.speed = speed;
    a.caps = caps;
    agents.push_back(a);
    return a.id;
  }
  hulk::task_id add_task(hulk::task_id id, const hulk::task_spec<2>& spec,
                         hulk::saturating_duration eta) {
    if (!id.valid() || tasks.count(id.value()) > 0) throw std::logic_error("bad id");
    task t{.id = id, .area = spec.area, .kind = spec.kind, .eta = eta};
    for (const auto& s : spec.subtasks) {
      sim::world_subtask<2> w;
      w.id = hulk::subtask_id{subtasks.size()};
      w.task = id;
      w.required = s.required;
      w.action = s.action;
      w.location = s.location;
      w.moving = spec.kind == hulk::task_kind::dynamic_known;
      w.hidden = spec.kind == hulk::task_kind::static_unknown;
      if (w.moving) w.heading = random_unit();
      if (!w.hidden) {
        w.detected_at = now;
        t.known.push_back(subtasks.size());
      }
      t.subtasks.push_back(subtasks.size());
      subtasks.push_back(w);
    }
    tasks.emplace(id.value(), t);
    order.push_back(id.value());
    return id;
  }
  void assign(hulk::agent_id a, hulk::task_id t) { agents.at(a.index()).task = t; }
  void schedule_failure(hulk::agent_id a, double time) { agents.at(a.index()).fails_at = time; }
  void schedule_random_failures(double alpha, double window, std::uint64_t seed) {
    // The draw of docs/scenario.md, written out: per agent in id order, u then the time.
    sim::random_engine r(seed);
    for (auto& a : agents) {
      const double u = sim::uniform01(r);
      const double when = sim::uniform(r, 0.0, window);
      if (u < alpha) a.fails_at = when;
    }
  }
  void set_plan(hulk::agent_id id, std::vector<co::plan_entry<2>> entries) {
    auto& a = agents.at(id.index());
    if (!a.alive) return;
    a.plan = std::move(entries);
    a.cursor = 0;
    a.leg_open = false;
    skip_stale(id.index());
    a.idle_reported = a.current() == nullptr;
    a.activity = activity_of(id.index());
  }

  const std::vector<sim::world_event>& step() {
    events.clear();
    const double t1 = static_cast<double>(steps + 1) * opt.dt;
    // 1
    for (std::size_t i = 0; i < agents.size(); ++i) {
      auto& a = agents[i];
      if (!a.alive || a.fails_at > t1 + opt.time_tolerance) continue;
      a.alive = false;
      a.activity = act::failed;
      emit(co::event_kind::agent_failed, a.id, {}, {});
      if (a.engaged.valid()) {
        auto& s = subtasks[a.engaged.index()];
        std::erase(s.participants, i);
        a.engaged = {};
        if (s.phase == phase::in_progress && !s.moving && s.participants.size() < s.required) {
          for (std::size_t p : s.participants) agents[p].engaged = {};
          s.participants.clear();
          s.phase = phase::pending;
          s.started_at = hulk::infinity;
          s.expected_end = hulk::infinity;
          emit(co::event_kind::subtask_interrupted, {}, s.id, s.task);
        }
      }
    }
    // 2
    move_targets();
    // 3
    for (std::size_t i = 0; i < agents.size(); ++i) {
      auto& a = agents[i];
      if (!a.alive || a.engaged.valid()) continue;
      const auto* e = a.current();
      if (e == nullptr) continue;
      const vec goal = e->is_visit() ? e->goal : subtasks[e->subtask.index()].location;
      if (!a.leg_open || (goal - a.leg_to).norm() > opt.arrival_tolerance) {
        a.leg_open = true;
        a.leg_from = a.pos;
        a.leg_to = goal;
        a.leg_start = now;
        a.leg_time = (goal - a.pos).norm() <= opt.arrival_tolerance
                         ? 0.0
                         : hulk::straight_line_navigation{}.travel_time(a.pos, goal, a.speed);
      }
      if (t1 >= a.leg_start + a.leg_time - opt.time_tolerance)
        a.pos = a.leg_to;
      else
        a.pos = a.leg_from + ((t1 - a.leg_start) / a.leg_time) * (a.leg_to - a.leg_from);
    }
    ++steps;
    now = t1;
    // 4: every hidden subtask against every agent, in id order.
    for (auto& s : subtasks) {
      if (!s.hidden) continue;
      for (const auto& a : agents)
        if (a.alive && a.task == s.task && (a.pos - s.location).norm() <= opt.sensing_radius) {
          s.hidden = false;
          s.detected_at = now;
          tasks.at(s.task.value()).known.push_back(s.id.index());
          emit(co::event_kind::subtask_detected, a.id, s.id, s.task);
          break;
        }
    }
    // 5
    for (auto& s : subtasks) {
      if (s.moving || s.phase != phase::in_progress) continue;
      if (s.expected_end > now + opt.time_tolerance) continue;
      s.phase = phase::done;
      s.done_at = now;
      emit(co::event_kind::subtask_done, {}, s.id, s.task);
      const std::vector<std::size_t> team = std::move(s.participants);
      s.participants.clear();
      for (std::size_t i : team) {
        agents[i].engaged = {};
        const auto* e = agents[i].current();
        if (e != nullptr && e->subtask == s.id)
          advance(i);
        else
          skip_stale(i);
      }
    }
    for (std::size_t i = 0; i < agents.size(); ++i) {
      auto& a = agents[i];
      if (!a.alive || a.engaged.valid()) continue;
      const auto* e = a.current();
      if (e == nullptr || !e->is_visit() || !reached(*e)) continue;
      if ((a.pos - e->goal).norm() > opt.arrival_tolerance) continue;
      emit(co::event_kind::goal_reached, a.id, {}, {});
      advance(i);
    }
    // 6: every pending static subtask against every agent.
    for (auto& s : subtasks) {
      if (s.moving || s.hidden || s.phase != phase::pending) continue;
      std::vector<std::size_t> ready;
      bool all_there = true, any = false;
      for (std::size_t i = 0; i < agents.size(); ++i) {
        const auto& a = agents[i];
        if (!a.alive || a.engaged.valid()) continue;
        const auto* e = a.current();
        if (e == nullptr || e->subtask != s.id) continue;
        any = true;
        if (!((a.pos - s.location).norm() <= opt.arrival_tolerance && reached(*e)))
          all_there = false;
        else if (a.caps.contains(s.action))
          ready.push_back(i);
      }
      if (!any || !all_there || ready.size() < s.required) continue;
      s.phase = phase::in_progress;
      s.started_at = now;
      s.expected_end =
          now +
          tasks.at(s.task.value()).eta(s.required, hulk::action_index(s.action), ready.size());
      s.participants = ready;
      for (std::size_t i : ready) agents[i].engaged = s.id;
      emit(co::event_kind::subtask_started, {}, s.id, s.task);
    }
    // 7: every target against every agent.
    for (auto& s : subtasks) {
      if (!s.moving || s.phase == phase::done) continue;
      std::vector<std::size_t> near;
      for (std::size_t i = 0; i < agents.size(); ++i) {
        const auto& a = agents[i];
        if (!a.alive || !a.caps.contains(s.action)) continue;
        const auto* e = a.current();
        if (e == nullptr || e->subtask != s.id || !reached(*e)) continue;
        if ((a.pos - s.location).norm() <= opt.capture_radius) near.push_back(i);
      }
      if (near.size() >= s.required) {
        if (s.phase == phase::pending) {
          s.phase = phase::in_progress;
          s.started_at = now;
          s.expected_end = now + opt.capture_dwell;
          emit(co::event_kind::subtask_started, {}, s.id, s.task);
        }
        s.participants = near;
        if (now + opt.time_tolerance >= s.started_at + opt.capture_dwell) {
          s.phase = phase::done;
          s.done_at = now;
          s.participants.clear();
          emit(co::event_kind::subtask_done, {}, s.id, s.task);
          for (std::size_t i = 0; i < agents.size(); ++i) {
            const auto* e = agents[i].current();
            if (agents[i].alive && e != nullptr && e->subtask == s.id) advance(i);
          }
        }
      } else if (s.phase == phase::in_progress) {
        s.participants.clear();
        s.phase = phase::pending;
        s.started_at = hulk::infinity;
        s.expected_end = hulk::infinity;
        emit(co::event_kind::subtask_interrupted, {}, s.id, s.task);
      }
    }
    // 8
    for (std::size_t i = 0; i < agents.size(); ++i) {
      auto& a = agents[i];
      a.activity = activity_of(i);
      if (a.alive && a.current() == nullptr && !a.idle_reported && !a.engaged.valid()) {
        a.idle_reported = true;
        emit(co::event_kind::agent_idle, a.id, {}, {});
      }
    }
    for (auto id : order) {
      const task& t = tasks.at(id);
      for (std::size_t k : t.subtasks)
        if (subtasks[k].moving && subtasks[k].phase != phase::done) {
          emit(co::event_kind::targets_moved, {}, {}, t.id);
          break;
        }
    }
    return events;
  }

  sim::world_options opt;
  sim::random_engine rng;
  double now = 0.0;
  std::size_t steps = 0;
  std::vector<sim::world_agent<2>> agents;
  std::vector<sim::world_subtask<2>> subtasks;
  std::map<std::uint32_t, task> tasks;
  std::vector<std::uint32_t> order;  // task ids in the order they were added
  std::vector<sim::world_event> events;

 private:
  void emit(co::event_kind k, hulk::agent_id a, hulk::subtask_id s, hulk::task_id t) {
    events.push_back({{.kind = k, .time = now, .agent = a, .subtask = s}, t});
  }
  vec random_unit() {
    vec v = vec::Zero();
    for (int d = 0; d < 2; ++d) v[d] = sim::standard_normal(rng);
    const double n = v.norm();
    if (n > 0.0)
      v /= n;
    else
      v[0] = 1.0;
    return v;
  }
  bool reached(const co::plan_entry<2>& e) const { return e.time <= now + opt.time_tolerance; }
  bool participates(const sim::world_subtask<2>& s, std::size_t i) const {
    return std::find(s.participants.begin(), s.participants.end(), i) != s.participants.end();
  }
  void skip_stale(std::size_t i) {
    auto& a = agents[i];
    while (a.cursor < a.plan.size()) {
      const auto& e = a.plan[a.cursor];
      if (e.is_visit()) break;
      const auto& s = subtasks[e.subtask.index()];
      if (!(s.phase == phase::done ||
            (s.phase == phase::in_progress && !s.moving && !participates(s, i))))
        break;
      ++a.cursor;
      a.leg_open = false;
    }
  }
  void advance(std::size_t i) {
    ++agents[i].cursor;
    agents[i].leg_open = false;
    skip_stale(i);
  }
  void move_targets() {
    const double step = opt.target_speed * opt.dt;
    const double noise = opt.target_heading_noise * std::sqrt(opt.dt);
    for (auto& s : subtasks) {
      if (!s.moving || s.phase == phase::done) continue;
      const auto& area = tasks.at(s.task.value()).area;
      vec h = s.heading;
      for (int d = 0; d < 2; ++d) h[d] += noise * sim::standard_normal(rng);
      const double n = h.norm();
      h = n > 0.0 ? vec(h / n) : s.heading;
      vec next = s.location + step * h;
      if ((next - area.center).norm() > area.radius) {
        const vec out = s.location - area.center;
        const double r = out.norm();
        if (r > 0.0) {
          const vec normal = out / r;
          h = h - 2.0 * h.dot(normal) * normal;
        } else {
          h = -h;
        }
        next = s.location + step * h;
        if ((next - area.center).norm() > area.radius) {
          next = s.location;
          if (r > 0.0) h = -(out / r);
        }
      }
      s.location = next;
      s.heading = h;
    }
  }
  act activity_of(std::size_t i) const {
    const auto& a = agents[i];
    if (!a.alive) return act::failed;
    if (a.engaged.valid()) return act::executing;
    const auto* e = a.current();
    if (e == nullptr) return act::idle;
    if (e->is_visit())
      return (a.pos - e->goal).norm() <= opt.arrival_tolerance ? act::waiting : act::travelling;
    const auto& s = subtasks[e->subtask.index()];
    if (s.moving) {
      if ((a.pos - s.location).norm() > opt.capture_radius) return act::travelling;
      return s.phase == phase::in_progress && participates(s, i) ? act::executing : act::waiting;
    }
    return (a.pos - s.location).norm() <= opt.arrival_tolerance ? act::waiting : act::travelling;
  }
};

}  // namespace naive_world
