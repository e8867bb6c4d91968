#include "lines/segment_chaining.h"

#include <algorithm>

namespace limner {

std::vector<LineChain> chain_segments(const std::vector<LineSegment>& segments) {
  struct End {
    int64_t node;
    int segment;
  };
  std::vector<End> ends;
  ends.reserve(segments.size() * 2);
  for (int s = 0; s < int(segments.size()); ++s)
    for (int e = 0; e < 2; ++e) ends.push_back({segments[size_t(s)].node[e], s});
  std::sort(ends.begin(), ends.end(), [](const End& x, const End& y) {
    return x.node != y.node ? x.node < y.node : x.segment < y.segment;
  });
  // The other segment at `node`, or −1 where the node is not a simple joint.
  auto next_at = [&](int64_t node, int from) {
    auto range = std::equal_range(ends.begin(), ends.end(), End{node, 0},
                                  [](const End& x, const End& y) { return x.node < y.node; });
    if (range.second - range.first != 2) return -1;
    const int other = range.first->segment == from ? (range.first + 1)->segment : range.first->segment;
    return other == from ? -1 : other;
  };

  std::vector<uint8_t> used(segments.size(), 0);
  std::vector<LineChain> chains;
  for (int first = 0; first < int(segments.size()); ++first) {
    if (used[size_t(first)]) continue;
    // Walk back from `first` through its node 0 to where the chain starts.
    int start = first;
    int64_t start_node = segments[size_t(first)].node[0];
    bool closed = false;
    for (;;) {
      const int previous = next_at(start_node, start);
      if (previous < 0 || used[size_t(previous)]) break;
      if (previous == first) {
        closed = true;
        break;
      }
      const LineSegment& p = segments[size_t(previous)];
      start_node = p.node[0] == start_node ? p.node[1] : p.node[0];
      start = previous;
    }
    if (closed) start_node = segments[size_t(first)].node[0], start = first;
    LineChain chain;
    chain.type = segments[size_t(start)].type;
    chain.closed = closed;
    int current = start;
    int64_t node = start_node;
    for (;;) {
      const LineSegment& s = segments[size_t(current)];
      used[size_t(current)] = 1;
      const int in = s.node[0] == node ? 0 : 1;
      if (chain.points.empty()) {
        chain.points.push_back(s.point[in]);
        chain.normals.push_back(s.normal[in]);
        chain.edge_lengths.push_back(s.edge_length);
      }
      chain.points.push_back(s.point[1 - in]);
      chain.normals.push_back(s.normal[1 - in]);
      chain.edge_lengths.push_back(s.edge_length);
      node = s.node[1 - in];
      const int next = next_at(node, current);
      if (next < 0 || used[size_t(next)]) break;
      current = next;
    }
    if (chain.closed && chain.points.size() > 1) {  // the walk came back to its first point
      chain.points.pop_back();
      chain.normals.pop_back();
      chain.edge_lengths.pop_back();
    }
    chains.push_back(std::move(chain));
  }
  return chains;
}

void join_chain_ends(std::vector<LineChain>& chains, float tolerance) {
  const float tolerance2 = tolerance * tolerance;
  auto near = [&](const Vec3f& a, const Vec3f& b) { return (a - b).squaredNorm() <= tolerance2; };
  auto append = [](LineChain& to, LineChain& from) {  // from's first point follows to's last
    to.points.insert(to.points.end(), from.points.begin() + 1, from.points.end());
    to.normals.insert(to.normals.end(), from.normals.begin() + 1, from.normals.end());
    to.edge_lengths.insert(to.edge_lengths.end(), from.edge_lengths.begin() + 1, from.edge_lengths.end());
  };
  auto reverse = [](LineChain& chain) {
    std::reverse(chain.points.begin(), chain.points.end());
    std::reverse(chain.normals.begin(), chain.normals.end());
    std::reverse(chain.edge_lengths.begin(), chain.edge_lengths.end());
  };
  bool joined = true;
  while (joined) {
    joined = false;
    for (size_t i = 0; i < chains.size() && !joined; ++i) {
      if (chains[i].closed || chains[i].points.size() < 2) continue;
      for (size_t j = i + 1; j < chains.size() && !joined; ++j) {
        if (chains[j].closed || chains[j].points.size() < 2 || chains[j].type != chains[i].type) continue;
        LineChain& a = chains[i];
        LineChain& b = chains[j];
        if (near(a.points.back(), b.points.back())) reverse(b);
        else if (near(a.points.front(), b.points.front())) reverse(a);
        else if (near(a.points.front(), b.points.back())) std::swap(a, b);
        else if (!near(a.points.back(), b.points.front())) continue;
        append(a, b);
        chains.erase(chains.begin() + std::ptrdiff_t(j));
        joined = true;
      }
    }
  }
  for (LineChain& chain : chains)
    if (!chain.closed && chain.points.size() > 3 && near(chain.points.front(), chain.points.back())) {
      chain.points.pop_back();
      chain.normals.pop_back();
      chain.edge_lengths.pop_back();
      chain.closed = true;
    }
}

}  // namespace limner
