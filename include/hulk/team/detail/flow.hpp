#pragma once
/// @file
/// A flow network over Boost.Graph with paired reverse edges, as Boost's max-flow and
/// min-cost-flow algorithms require; used by subteam formation.

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/push_relabel_max_flow.hpp>
#include <boost/graph/successive_shortest_path_nonnegative_weights.hpp>

#include <cmath>
#include <cstddef>

namespace hulk::team::detail {

using flow_traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
using flow_graph = boost::adjacency_list<
    boost::vecS, boost::vecS, boost::directedS, boost::no_property,
    boost::property<
        boost::edge_capacity_t, long,
        boost::property<boost::edge_residual_capacity_t, long,
                        boost::property<boost::edge_reverse_t, flow_traits::edge_descriptor,
                                        boost::property<boost::edge_weight_t, double>>>>>;
using flow_edge = flow_traits::edge_descriptor;

class network {
 public:
  explicit network(std::size_t vertices) : g_(vertices) {}
  /// Costs are whole microseconds held in doubles (see `micros`): the reduced costs of
  /// successive shortest paths then stay exact (no negative round-off, which Boost's
  /// Dijkstra rejects), and Boost's "infinite" distances add without the signed overflow
  /// integer weights hit.
  flow_edge add(std::size_t u, std::size_t v, long capacity, double cost) {
    auto cap = get(boost::edge_capacity, g_);
    auto rev = get(boost::edge_reverse, g_);
    auto w = get(boost::edge_weight, g_);
    const flow_edge e = boost::add_edge(u, v, g_).first;
    const flow_edge r = boost::add_edge(v, u, g_).first;
    cap[e] = capacity;
    cap[r] = 0;
    w[e] = cost;
    w[r] = -cost;
    rev[e] = r;
    rev[r] = e;
    return e;
  }
  long max_flow(std::size_t s, std::size_t t) { return boost::push_relabel_max_flow(g_, s, t); }
  void min_cost_max_flow(std::size_t s, std::size_t t) {
    boost::successive_shortest_path_nonnegative_weights(g_, s, t);
  }
  /// Flow on an edge after a flow algorithm ran.
  [[nodiscard]] long flow(flow_edge e) const {
    return get(boost::edge_capacity, g_)[e] - get(boost::edge_residual_capacity, g_)[e];
  }

 private:
  flow_graph g_;
};

/// A time as whole microseconds (flow costs; see `network::add`).
[[nodiscard]] inline double micros(double t) { return std::round(t * 1e6); }

}  // namespace hulk::team::detail
