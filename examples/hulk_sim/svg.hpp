// Plain SVG drawings of a run (the paper's Fig. 3 and Fig. 4): a snapshot of the world
// (regions, bases, agents coloured by type, subteams, the legs agents are on) and a
// timeline of the subteams and of the agents' modes. No dependency beyond the standard
// library; the example fills the plain-data inputs.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace hulk_sim {

struct snapshot {
  double time = 0.0;
  double width = 30.0, height = 25.0;
  std::vector<Eigen::Vector2d> bases;
  struct region {
    Eigen::Vector2d center;
    double radius = 3.0;
    std::string label;
    int kind = 0;   ///< 0 delivery (static known), 1 surveillance (static unknown), 2 capture
    int state = 0;  ///< 0 pending, 1 executing, 2 finished, 3 failed
  };
  std::vector<region> regions;
  struct agent {
    Eigen::Vector2d pos;
    int type = 0;  ///< Index into the fleet's types
    int mode = 0;  ///< 0 idle, 1 travelling, 2 waiting, 3 executing, 4 failed
    bool has_goal = false;
    Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  };
  std::vector<agent> agents;
  struct team {
    std::vector<Eigen::Vector2d> members;
    Eigen::Vector2d region;
  };
  std::vector<team> teams;
  std::vector<std::string> type_names;
};

inline const char* type_colour(int t) {
  static const char* c[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b", "#e377c2"};
  return c[static_cast<std::size_t>(t) % 6];
}
inline const char* kind_colour(int k) {
  static const char* c[] = {"#ffbf00", "#17becf", "#ff7f0e"};
  return c[static_cast<std::size_t>(k) % 3];
}
inline const char* mode_colour(int m) {
  static const char* c[] = {"#999999", "#1f77b4", "#ff7f0e", "#2ca02c", "#000000"};
  return c[static_cast<std::size_t>(m) % 5];
}

inline std::string escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (ch == '<') out += "&lt;";
    else if (ch == '>') out += "&gt;";
    else if (ch == '&') out += "&amp;";
    else if (ch == '"') out += "&quot;";
    else out += ch;
  }
  return out;
}

/// The world at one instant, 20 px per metre, y up.
inline std::string snapshot_svg(const snapshot& s) {
  const double k = 20.0, margin = 20.0;
  const double W = s.width * k + 2 * margin, H = s.height * k + 2 * margin + 40;
  auto X = [&](double x) { return margin + x * k; };
  auto Y = [&](double y) { return margin + (s.height - y) * k; };
  std::ostringstream o;
  o << std::fixed << std::setprecision(1);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << ' ' << H
    << "\" font-family=\"sans-serif\" font-size=\"10\">\n";
  o << "<rect x=\"" << margin << "\" y=\"" << margin << "\" width=\"" << s.width * k << "\" height=\"" << s.height * k
    << "\" fill=\"#fafafa\" stroke=\"#333\"/>\n";
  for (const auto& r : s.regions) {
    const double op = r.state == 2 ? 0.12 : r.state == 3 ? 0.05 : 0.3;
    o << "<circle cx=\"" << X(r.center.x()) << "\" cy=\"" << Y(r.center.y()) << "\" r=\"" << r.radius * k << "\" fill=\""
      << kind_colour(r.kind) << "\" fill-opacity=\"" << op << "\" stroke=\"" << kind_colour(r.kind) << "\""
      << (r.state == 1 ? " stroke-width=\"2.5\"" : "") << (r.state == 2 ? " stroke-dasharray=\"4 3\"" : "") << "/>\n";
    o << "<text x=\"" << X(r.center.x()) << "\" y=\"" << Y(r.center.y()) - r.radius * k - 2 << "\" text-anchor=\"middle\">"
      << escape(r.label) << "</text>\n";
  }
  for (const auto& b : s.bases)
    o << "<rect x=\"" << X(b.x()) - 8 << "\" y=\"" << Y(b.y()) - 8 << "\" width=\"16\" height=\"16\" fill=\"none\" stroke=\"#000\" stroke-width=\"2\"/>\n";
  for (const auto& t : s.teams)
    for (const auto& m : t.members)
      o << "<line x1=\"" << X(m.x()) << "\" y1=\"" << Y(m.y()) << "\" x2=\"" << X(t.region.x()) << "\" y2=\"" << Y(t.region.y())
        << "\" stroke=\"#666\" stroke-opacity=\"0.25\"/>\n";
  for (const auto& a : s.agents)
    if (a.has_goal && a.mode == 1)
      o << "<line x1=\"" << X(a.pos.x()) << "\" y1=\"" << Y(a.pos.y()) << "\" x2=\"" << X(a.goal.x()) << "\" y2=\"" << Y(a.goal.y())
        << "\" stroke=\"" << type_colour(a.type) << "\" stroke-dasharray=\"2 2\"/>\n";
  for (const auto& a : s.agents)
    o << "<circle cx=\"" << X(a.pos.x()) << "\" cy=\"" << Y(a.pos.y()) << "\" r=\"3.5\" fill=\"" << (a.mode == 4 ? "#000" : type_colour(a.type))
      << "\" stroke=\"" << mode_colour(a.mode) << "\"/>\n";
  double lx = margin;
  const double ly = H - 22;
  o << "<text x=\"" << lx << "\" y=\"" << ly - 6 << "\">t = " << s.time << " s</text>\n";
  lx += 80;
  for (std::size_t t = 0; t < s.type_names.size(); ++t, lx += 90)
    o << "<circle cx=\"" << lx << "\" cy=\"" << ly - 10 << "\" r=\"4\" fill=\"" << type_colour(static_cast<int>(t)) << "\"/><text x=\""
      << lx + 8 << "\" y=\"" << ly - 6 << "\">" << escape(s.type_names[t]) << "</text>\n";
  const char* kinds[] = {"delivery", "surveillance", "capture"};
  for (int q = 0; q < 3; ++q, lx += 100)
    o << "<rect x=\"" << lx - 5 << "\" y=\"" << ly - 15 << "\" width=\"10\" height=\"10\" fill=\"" << kind_colour(q)
      << "\" fill-opacity=\"0.4\"/><text x=\"" << lx + 8 << "\" y=\"" << ly - 6 << "\">" << kinds[q] << "</text>\n";
  o << "</svg>\n";
  return o.str();
}

struct timeline {
  std::vector<double> time;
  std::vector<std::array<double, 5>> modes;   ///< idle, travelling, waiting, executing, failed
  std::vector<double> teams;                  ///< Number of subteams
  std::vector<std::vector<double>> by_type;   ///< Agents in subteams, per type
  std::vector<double> releases;               ///< Mission release times
  std::vector<std::string> type_names;
  double agents = 0;
};

/// Two stacked panels: subteams and their composition (top), agent modes (bottom).
inline std::string timeline_svg(const timeline& tl) {
  const double W = 900, panel = 220, margin = 50, gap = 40;
  const double H = 2 * panel + gap + 2 * margin;
  const double tmax = tl.time.empty() ? 1.0 : std::max(1.0, tl.time.back());
  double top_max = 1.0;
  for (std::size_t i = 0; i < tl.time.size(); ++i) {
    double s = 0;
    for (double v : tl.by_type[i]) s += v;
    top_max = std::max({top_max, s, tl.teams[i]});
  }
  auto X = [&](double t) { return margin + (W - 2 * margin) * t / tmax; };
  auto Y1 = [&](double v) { return margin + panel * (1.0 - v / top_max); };
  auto Y2 = [&](double v) { return margin + panel + gap + panel * (1.0 - v / std::max(1.0, tl.agents)); };
  std::ostringstream o;
  o << std::fixed << std::setprecision(1);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  for (int p = 0; p < 2; ++p) {
    const double y0 = margin + p * (panel + gap);
    o << "<rect x=\"" << margin << "\" y=\"" << y0 << "\" width=\"" << W - 2 * margin << "\" height=\"" << panel
      << "\" fill=\"none\" stroke=\"#333\"/>\n";
  }
  for (double r : tl.releases)
    o << "<line x1=\"" << X(r) << "\" y1=\"" << margin << "\" x2=\"" << X(r) << "\" y2=\"" << H - margin
      << "\" stroke=\"#aaa\" stroke-dasharray=\"3 3\"/>\n";
  // Top: agents in subteams by type, stacked, and the number of subteams.
  const std::size_t types = tl.type_names.size();
  std::vector<double> base(tl.time.size(), 0.0);
  for (std::size_t ty = 0; ty < types; ++ty) {
    std::ostringstream up, down;
    for (std::size_t i = 0; i < tl.time.size(); ++i) up << X(tl.time[i]) << ',' << Y1(base[i] + tl.by_type[i][ty]) << ' ';
    for (std::size_t i = tl.time.size(); i-- > 0;) down << X(tl.time[i]) << ',' << Y1(base[i]) << ' ';
    o << "<polygon points=\"" << up.str() << down.str() << "\" fill=\"" << type_colour(static_cast<int>(ty)) << "\" fill-opacity=\"0.45\"/>\n";
    for (std::size_t i = 0; i < tl.time.size(); ++i) base[i] += tl.by_type[i][ty];
  }
  {
    std::ostringstream pts;
    for (std::size_t i = 0; i < tl.time.size(); ++i) pts << X(tl.time[i]) << ',' << Y1(tl.teams[i]) << ' ';
    o << "<polyline points=\"" << pts.str() << "\" fill=\"none\" stroke=\"#000\" stroke-width=\"1.5\"/>\n";
  }
  o << "<text x=\"" << margin << "\" y=\"" << margin - 8 << "\">agents in subteams by type (areas) and number of subteams (line), max "
    << top_max << "</text>\n";
  // Bottom: modes.
  const char* names[] = {"idle", "travelling", "waiting", "executing", "failed"};
  for (int m = 0; m < 5; ++m) {
    std::ostringstream pts;
    for (std::size_t i = 0; i < tl.time.size(); ++i) pts << X(tl.time[i]) << ',' << Y2(tl.modes[i][static_cast<std::size_t>(m)]) << ' ';
    o << "<polyline points=\"" << pts.str() << "\" fill=\"none\" stroke=\"" << mode_colour(m) << "\" stroke-width=\"1.5\"/>\n";
    o << "<text x=\"" << margin + 10 + 110 * m << "\" y=\"" << margin + panel + gap - 8 << "\" fill=\"" << mode_colour(m) << "\">"
      << names[m] << "</text>\n";
  }
  o << "<text x=\"" << W - margin << "\" y=\"" << H - margin + 16 << "\" text-anchor=\"end\">time [s], 0 .. " << tmax << "</text>\n";
  for (std::size_t ty = 0; ty < types; ++ty)
    o << "<text x=\"" << W - margin - 100 * static_cast<double>(types - ty) << "\" y=\"" << margin - 8 << "\" fill=\""
      << type_colour(static_cast<int>(ty)) << "\">" << escape(tl.type_names[ty]) << "</text>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace hulk_sim
