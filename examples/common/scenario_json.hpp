#pragma once
// Scenario files for hulk's examples: hulk::scenario::scenario <-> JSON, with nlohmann/json
// (Debian: nlohmann-json3-dev; CMake: find_package(nlohmann_json 3 REQUIRED), target
// nlohmann_json::nlohmann_json). The library itself knows no file format; this header lives
// with the examples, which add examples/common to their include path.
//
// The schema is in docs/scenario.md: every key is the name of a field of the plain-data
// scenario (hulk/scenario/scenario.hpp), so a path such as missions[2].tasks[0].radius
// names the same thing in the file, in the struct and in every error message.
//
// Reading is strict. Syntax errors, duplicate keys, unknown keys, values of the wrong type
// and missing required keys throw hulk::invalid_argument ("<file>: <path>: <what>"; a
// syntax error or a number too large for a double gives its line and column; messages
// are one line: control characters of keys and names, and the bytes of a syntax error
// that are not printable ASCII, are written as \xNN), and so does any problem
// hulk::scenario::validate finds. No other exception leaves the reader but std::bad_alloc.
// The scenario is parsed into a temporary and returned whole: nothing is half-loaded.
// Writing validates first, so that a written file always reads back, equal to what was
// written (numbers are printed with enough digits to round-trip).

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <cctype>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <ostream>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hulk/core/error.hpp"
#include "hulk/core/escape.hpp"
#include "hulk/scenario/scenario.hpp"
#include "hulk/scenario/validate.hpp"

namespace hulk::scenario {

namespace json_detail {

using json = nlohmann::json;
// Field paths (`base.key`, `base[i]`) are validate()'s own, so that the reader's errors and
// the validator's name a field the same way.
using hulk::scenario::detail::element;
using hulk::scenario::detail::field;

[[nodiscard]] inline std::string type_name(const json& v) {
  switch (v.type()) {
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array";
    case json::value_t::string: {
      std::string out = "the string ";
      out.append(v.dump());
      return out;
    }
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::null:
      return "null";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return "the integer " + v.dump();
    case json::value_t::number_float:
      return "the number " + v.dump();
    default:
      return "a value of another kind";
  }
}

[[noreturn]] inline void fail(std::string_view path, std::string_view what) {
  std::string message(path.empty() ? std::string_view("top level") : path);
  message.append(": ");
  message.append(what);
  throw invalid_argument(hulk::one_line(message));
}

[[noreturn]] inline void wrong_type(std::string_view path, std::string_view expected,
                                    const json& found) {
  std::string what = "expected ";
  what.append(expected);
  what.append(", found ");
  what.append(type_name(found));
  fail(path, what);
}

/// `v` must be an object whose keys are among `allowed`.
inline void expect_object(const json& v, std::string_view path,
                          std::initializer_list<std::string_view> allowed) {
  if (!v.is_object()) wrong_type(path, "an object", v);
  for (const auto& item : v.items()) {
    bool known = false;
    for (std::string_view k : allowed) known = known || k == item.key();
    if (known) continue;
    std::string what = "unknown key (expected ";
    bool first = true;
    for (std::string_view k : allowed) {
      if (!first) what.append(", ");
      what.append(k);
      first = false;
    }
    what.push_back(')');
    fail(field(path, item.key()), what);
  }
}

/// The value of `key` in object `v`; nullptr when absent and optional.
[[nodiscard]] inline const json* member(const json& v, std::string_view path, const char* key,
                                        bool required) {
  const auto it = v.find(key);
  if (it == v.end()) {
    if (required) fail(field(path, key), "missing (a required key)");
    return nullptr;
  }
  return &*it;
}

[[nodiscard]] inline double number(const json& v, std::string_view path) {
  if (!v.is_number()) wrong_type(path, "a number", v);
  return v.get<double>();
}

[[nodiscard]] inline std::uint64_t unsigned_integer(const json& v, std::string_view path) {
  if (v.is_number_unsigned()) return v.get<std::uint64_t>();
  if (v.is_number_integer()) fail(path, "expected a non-negative integer, found " + v.dump());
  wrong_type(path, "a non-negative integer", v);
}

[[nodiscard]] inline std::size_t size(const json& v, std::string_view path) {
  return static_cast<std::size_t>(unsigned_integer(v, path));
}

[[nodiscard]] inline std::string text(const json& v, std::string_view path) {
  if (!v.is_string()) wrong_type(path, "a string", v);
  return v.get<std::string>();
}

[[nodiscard]] inline const json& array(const json& v, std::string_view path) {
  if (!v.is_array()) wrong_type(path, "an array", v);
  return v;
}

[[nodiscard]] inline Eigen::Vector2d point(const json& v, std::string_view path) {
  if (!v.is_array() || v.size() != 2) wrong_type(path, "a point [x, y]", v);
  return Eigen::Vector2d(number(v[0], element(path, 0)), number(v[1], element(path, 1)));
}

[[nodiscard]] inline std::vector<std::string> texts(const json& v, std::string_view path) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < array(v, path).size(); ++k)
    out.push_back(text(v[k], element(path, k)));
  return out;
}

[[nodiscard]] inline std::vector<double> numbers(const json& v, std::string_view path) {
  std::vector<double> out;
  for (std::size_t k = 0; k < array(v, path).size(); ++k)
    out.push_back(number(v[k], element(path, k)));
  return out;
}

/// Reads `key` of `v` into `out` with `read` when present (required keys must be).
template <class T, class Read>
void read_key(const json& v, std::string_view path, const char* key, bool required, T& out,
              Read read) {
  if (const json* m = member(v, path, key, required)) out = read(*m, field(path, key));
}

inline world_parameters read_world(const json& v, std::string_view path) {
  expect_object(v, path,
                {"width", "height", "dt", "time_limit", "sensing_radius", "capture_radius",
                 "capture_dwell", "target_speed", "target_heading_noise"});
  world_parameters w;
  read_key(v, path, "width", false, w.width, number);
  read_key(v, path, "height", false, w.height, number);
  read_key(v, path, "dt", false, w.dt, number);
  read_key(v, path, "time_limit", false, w.time_limit, number);
  read_key(v, path, "sensing_radius", false, w.sensing_radius, number);
  read_key(v, path, "capture_radius", false, w.capture_radius, number);
  read_key(v, path, "capture_dwell", false, w.capture_dwell, number);
  read_key(v, path, "target_speed", false, w.target_speed, number);
  read_key(v, path, "target_heading_noise", false, w.target_heading_noise, number);
  return w;
}

inline release_distribution read_releases(const json& v, std::string_view path) {
  expect_object(v, path, {"mean", "sd", "min_gap", "resolution"});
  release_distribution r;
  read_key(v, path, "mean", false, r.mean, number);
  read_key(v, path, "sd", false, r.sd, number);
  read_key(v, path, "min_gap", false, r.min_gap, number);
  read_key(v, path, "resolution", false, r.resolution, number);
  return r;
}

inline method_parameters read_method(const json& v, std::string_view path) {
  expect_object(v, path, {"horizon", "replan_fraction", "redundancy", "alpha", "failure_window"});
  method_parameters m;
  read_key(v, path, "horizon", false, m.horizon, size);
  read_key(v, path, "replan_fraction", false, m.replan_fraction, number);
  read_key(v, path, "redundancy", false, m.redundancy, number);
  read_key(v, path, "alpha", false, m.alpha, number);
  read_key(v, path, "failure_window", false, m.failure_window, number);
  return m;
}

inline agent_type read_agent_type(const json& v, std::string_view path) {
  expect_object(v, path, {"name", "actions", "speed", "count"});
  agent_type t;
  read_key(v, path, "name", true, t.name, text);
  read_key(v, path, "actions", true, t.actions, texts);
  read_key(v, path, "speed", false, t.speed, number);
  read_key(v, path, "count", true, t.count, size);
  return t;
}

inline subtask read_subtask(const json& v, std::string_view path) {
  expect_object(v, path, {"required", "action", "location"});
  subtask j;
  read_key(v, path, "required", true, j.required, size);
  read_key(v, path, "action", true, j.action, text);
  read_key(v, path, "location", true, j.location, point);
  return j;
}

inline task_kind read_kind(const json& v, std::string_view path) {
  const std::string k = text(v, path);
  const auto kind = parse_task_kind(k);
  if (!kind)
    fail(path,
         "unknown task kind '" + k + "' (expected static_known, static_unknown or dynamic_known)");
  return *kind;
}

template <class T, class Read>
std::vector<T> read_array(const json& v, std::string_view path, Read read) {
  std::vector<T> out;
  for (std::size_t k = 0; k < array(v, path).size(); ++k)
    out.push_back(read(v[k], element(path, k)));
  return out;
}

inline task read_task(const json& v, std::string_view path) {
  expect_object(v, path, {"name", "label", "kind", "center", "radius", "subtasks"});
  task t;
  read_key(v, path, "name", true, t.name, text);
  read_key(v, path, "label", true, t.label, text);
  read_key(v, path, "kind", true, t.kind, read_kind);
  read_key(v, path, "center", true, t.center, point);
  read_key(v, path, "radius", false, t.radius, number);
  read_key(v, path, "subtasks", true, t.subtasks, [](const json& a, std::string_view p) {
    return read_array<subtask>(a, p, read_subtask);
  });
  return t;
}

inline mission read_mission(const json& v, std::string_view path) {
  expect_object(v, path, {"name", "release", "formula", "tasks"});
  mission m;
  read_key(v, path, "name", true, m.name, text);
  if (const json* r = member(v, path, "release", false))
    m.release = number(*r, field(path, "release"));
  read_key(v, path, "formula", true, m.formula, text);
  read_key(v, path, "tasks", true, m.tasks,
           [](const json& a, std::string_view p) { return read_array<task>(a, p, read_task); });
  return m;
}

inline scenario read_root(const json& v) {
  expect_object(v, "",
                {"name", "generated_by", "seed", "actions", "base_durations", "duration_floor",
                 "world", "fleet", "bases", "releases", "method", "missions"});
  scenario s;
  read_key(v, "", "name", true, s.name, text);
  read_key(v, "", "generated_by", false, s.generated_by, text);
  read_key(v, "", "seed", false, s.seed, unsigned_integer);
  read_key(v, "", "actions", true, s.actions, texts);
  read_key(v, "", "base_durations", true, s.base_durations, numbers);
  read_key(v, "", "duration_floor", false, s.duration_floor, number);
  read_key(v, "", "world", false, s.world, read_world);
  read_key(v, "", "fleet", true, s.fleet, [](const json& a, std::string_view p) {
    return read_array<agent_type>(a, p, read_agent_type);
  });
  read_key(v, "", "bases", true, s.bases, [](const json& a, std::string_view p) {
    return read_array<Eigen::Vector2d>(a, p, point);
  });
  read_key(v, "", "releases", false, s.releases, read_releases);
  read_key(v, "", "method", false, s.method, read_method);
  read_key(v, "", "missions", true, s.missions, [](const json& a, std::string_view p) {
    return read_array<mission>(a, p, read_mission);
  });
  return s;
}


/// " (JSON has no NaN or Infinity ...)" when the byte nlohmann stopped at (1-based `byte`)
/// ends one of the non-JSON number spellings that other writers produce; "" otherwise.
[[nodiscard]] inline std::string non_json_number_hint(std::string_view text, std::size_t byte) {
  if (byte == 0 || byte > text.size()) return {};
  std::size_t start = byte - 1;
  while (start > 0 &&
         (std::isalpha(static_cast<unsigned char>(text[start - 1])) != 0 || text[start - 1] == '-'))
    --start;
  std::string_view word = text.substr(start);
  if (!word.empty() && word.front() == '-') word.remove_prefix(1);
  for (const std::string_view w : {"NaN", "nan", "Infinity", "inf"})
    if (word.substr(0, w.size()) == w)
      return " (JSON has no NaN or Infinity: write a finite number)";
  return {};
}

/// "line L, column C: " of the first occurrence of the number `token` outside strings; ""
/// when it cannot be found.
[[nodiscard]] inline std::string number_position(std::string_view text, std::string_view token) {
  std::size_t line = 1, column = 1;
  bool in_string = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (in_string) {
      if (c == '\\') {
        ++k;
        ++column;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (text.substr(k, token.size()) == token) {
      return "line " + std::to_string(line) + ", column " + std::to_string(column) + ": ";
    }
    if (k < text.size() && text[k] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {};
}

/// Parses JSON text; duplicate keys and syntax errors throw hulk::invalid_argument.
inline json parse_json(std::string_view text) {
  struct frame {
    bool is_array = false;
    std::size_t index = 0;
    std::string key{};
    std::set<std::string> keys{};
    std::string path{};
  };
  std::vector<frame> stack;
  const auto child_path = [&stack]() -> std::string {
    if (stack.empty()) return {};
    const frame& f = stack.back();
    return f.is_array ? element(f.path, f.index) : field(f.path, f.key);
  };
  const auto ended = [&stack] {
    if (!stack.empty() && stack.back().is_array) ++stack.back().index;
  };
  const json::parser_callback_t track = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start: {
        frame f;
        f.is_array = event == json::parse_event_t::array_start;
        f.path = child_path();
        stack.push_back(std::move(f));
        break;
      }
      case json::parse_event_t::key: {
        frame& f = stack.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second) fail(field(f.path, f.key), "duplicate key");
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        stack.pop_back();
        ended();
        break;
      case json::parse_event_t::value:
        ended();
        break;
    }
    return true;
  };
  try {
    return json::parse(text.begin(), text.end(), track);
  } catch (const json::parse_error& e) {
    // "[json.exception.parse_error.101] parse error at line 3, column 5: ..." -> "line 3, ..."
    std::string_view what = e.what();
    const std::string_view marker = "parse error at ";
    if (const auto at = what.find(marker); at != std::string_view::npos)
      what.remove_prefix(at + marker.size());
    std::string message = "not valid JSON: ";
    message.append(hulk::escape_text(what));
    message.append(non_json_number_hint(text, e.byte));
    throw invalid_argument(message);
  } catch (const json::out_of_range& e) {
    // nlohmann reports "number overflow parsing '1e999'" without a position: find it.
    std::string_view what = e.what();
    const std::string_view marker = "number overflow parsing '";
    const auto at = what.find(marker);
    if (at == std::string_view::npos) throw invalid_argument("not valid JSON: " + hulk::escape_text(what));
    std::string_view number = what.substr(at + marker.size());
    if (!number.empty() && number.back() == '\'') number.remove_suffix(1);
    std::string message = "not valid JSON: ";
    message.append(number_position(text, number));
    message.append(hulk::escape_text(number));
    message.append(" is too large for a double (the largest is about 1.8e308)");
    throw invalid_argument(message);
  }
}

/// Writes `v` (a string or a number) as JSON.
template <class T>
void scalar(std::ostream& os, const T& v) {
  os << json(v).dump();
}

inline void write_point(std::ostream& os, const Eigen::Vector2d& p) {
  os << '[';
  scalar(os, p.x());
  os << ", ";
  scalar(os, p.y());
  os << ']';
}

template <class T, class Write>
void list(std::ostream& os, const std::vector<T>& items, Write write) {
  os << '[';
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (k) os << ", ";
    write(os, items[k]);
  }
  os << ']';
}

inline void write_task(std::ostream& os, const task& t, const std::string& indent) {
  os << indent << "{\n";
  os << indent << "  \"name\": ";
  scalar(os, t.name);
  os << ", \"label\": ";
  scalar(os, t.label);
  os << ", \"kind\": ";
  scalar(os, std::string(to_string(t.kind)));
  os << ",\n" << indent << "  \"center\": ";
  write_point(os, t.center);
  os << ", \"radius\": ";
  scalar(os, t.radius);
  os << ",\n" << indent << "  \"subtasks\": [\n";
  for (std::size_t k = 0; k < t.subtasks.size(); ++k) {
    const subtask& j = t.subtasks[k];
    os << indent << "    {\"required\": " << j.required << ", \"action\": ";
    scalar(os, j.action);
    os << ", \"location\": ";
    write_point(os, j.location);
    os << (k + 1 < t.subtasks.size() ? "},\n" : "}\n");
  }
  os << indent << "  ]\n" << indent << '}';
}

}  // namespace json_detail

/// Parses a scenario from JSON text and validates it. `where` (a file name) prefixes every
/// error message. Throws hulk::invalid_argument (see the file comment).
[[nodiscard]] inline scenario parse_scenario(std::string_view text, const std::string& where = {}) {
  try {
    scenario s = json_detail::read_root(json_detail::parse_json(text));
    validate(s);
    return s;
  } catch (const invalid_argument& e) {
    if (where.empty()) throw;
    std::string message = where;
    message.append(": ");
    message.append(e.what());
    throw invalid_argument(hulk::one_line(message));
  }
}

/// Reads and validates the scenario file at `path`.
[[nodiscard]] inline scenario read_scenario(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::string message = path;
    message.append(": cannot open the file");
    throw invalid_argument(message);
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_scenario(buffer.str(), path);
}

/// Writes `s` as JSON (validated first: throws hulk::invalid_argument for a scenario that
/// would not read back). Keys come in the order of the struct's fields; one subtask a line.
inline void write_scenario(std::ostream& os, const scenario& s) {
  using json_detail::list;
  using json_detail::scalar;
  using json_detail::write_point;
  validate(s);
  const auto text_item = [](std::ostream& o, const std::string& x) { scalar(o, x); };
  const auto number_item = [](std::ostream& o, double x) { scalar(o, x); };
  os << "{\n  \"name\": ";
  scalar(os, s.name);
  os << ",\n";
  if (!s.generated_by.empty()) {
    os << "  \"generated_by\": ";
    scalar(os, s.generated_by);
    os << ",\n";
  }
  os << "  \"seed\": " << s.seed << ",\n  \"actions\": ";
  list(os, s.actions, text_item);
  os << ",\n  \"base_durations\": ";
  list(os, s.base_durations, number_item);
  os << ",\n  \"duration_floor\": ";
  scalar(os, s.duration_floor);
  const world_parameters& w = s.world;
  os << ",\n  \"world\": {\"width\": ";
  scalar(os, w.width);
  os << ", \"height\": ";
  scalar(os, w.height);
  os << ", \"dt\": ";
  scalar(os, w.dt);
  os << ", \"time_limit\": ";
  scalar(os, w.time_limit);
  os << ",\n            \"sensing_radius\": ";
  scalar(os, w.sensing_radius);
  os << ", \"capture_radius\": ";
  scalar(os, w.capture_radius);
  os << ", \"capture_dwell\": ";
  scalar(os, w.capture_dwell);
  os << ",\n            \"target_speed\": ";
  scalar(os, w.target_speed);
  os << ", \"target_heading_noise\": ";
  scalar(os, w.target_heading_noise);
  os << "},\n  \"fleet\": [\n";
  for (std::size_t k = 0; k < s.fleet.size(); ++k) {
    const agent_type& t = s.fleet[k];
    os << "    {\"name\": ";
    scalar(os, t.name);
    os << ", \"actions\": ";
    list(os, t.actions, text_item);
    os << ", \"speed\": ";
    scalar(os, t.speed);
    os << ", \"count\": " << t.count << (k + 1 < s.fleet.size() ? "},\n" : "}\n");
  }
  os << "  ],\n  \"bases\": ";
  list(os, s.bases, [](std::ostream& o, const Eigen::Vector2d& p) { write_point(o, p); });
  const release_distribution& r = s.releases;
  os << ",\n  \"releases\": {\"mean\": ";
  scalar(os, r.mean);
  os << ", \"sd\": ";
  scalar(os, r.sd);
  os << ", \"min_gap\": ";
  scalar(os, r.min_gap);
  os << ", \"resolution\": ";
  scalar(os, r.resolution);
  const method_parameters& m = s.method;
  os << "},\n  \"method\": {\"horizon\": " << m.horizon << ", \"replan_fraction\": ";
  scalar(os, m.replan_fraction);
  os << ", \"redundancy\": ";
  scalar(os, m.redundancy);
  os << ", \"alpha\": ";
  scalar(os, m.alpha);
  os << ", \"failure_window\": ";
  scalar(os, m.failure_window);
  os << "},\n  \"missions\": [\n";
  for (std::size_t i = 0; i < s.missions.size(); ++i) {
    const mission& ms = s.missions[i];
    os << "    {\n      \"name\": ";
    scalar(os, ms.name);
    if (ms.release) {
      os << ", \"release\": ";
      scalar(os, *ms.release);
    }
    os << ",\n      \"formula\": ";
    scalar(os, ms.formula);
    os << ",\n      \"tasks\": [\n";
    for (std::size_t j = 0; j < ms.tasks.size(); ++j) {
      json_detail::write_task(os, ms.tasks[j], "        ");
      os << (j + 1 < ms.tasks.size() ? ",\n" : "\n");
    }
    os << "      ]\n    }" << (i + 1 < s.missions.size() ? ",\n" : "\n");
  }
  os << "  ]\n}\n";
}

/// The scenario as JSON text (see write_scenario).
[[nodiscard]] inline std::string to_json(const scenario& s) {
  std::ostringstream os;
  write_scenario(os, s);
  return os.str();
}

}  // namespace hulk::scenario
