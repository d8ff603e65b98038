#include "learning/proto_objects/graph.h"

#include <algorithm>
#include <map>
#include <numeric>

namespace ontogeny::learning::proto_objects {
namespace {

// A small union-find over node indices.
class Components {
 public:
  explicit Components(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), std::size_t{0});
  }
  std::size_t root(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) {
    const std::size_t ra = root(a), rb = root(b);
    if (ra != rb) parent_[std::max(ra, rb)] = std::min(ra, rb);
  }

 private:
  std::vector<std::size_t> parent_;
};

template <class T>
void sort_unique(std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

std::vector<ObservedGraph> observed_graphs(const TrackedFrame& frame, double threshold) {
  std::map<int, std::size_t> node_of;  // instance id -> index in frame.instances
  for (std::size_t i = 0; i < frame.instances.size(); ++i) node_of[frame.instances[i].id] = i;

  Components components(frame.instances.size());
  std::vector<const PairInstance*> edges;
  for (const auto& p : frame.pairs) {
    if (p.confidence() < threshold - kConfidenceTolerance) continue;
    edges.push_back(&p);
    components.join(node_of.at(p.a), node_of.at(p.b));
  }

  // Gather each component's edges, nodes and features under its root.
  std::map<std::size_t, ObservedGraph> by_root;
  for (const PairInstance* p : edges) {
    ObservedGraph& g = by_root[components.root(node_of.at(p->a))];
    if (g.edges.empty() || p->confidence() < g.min_confidence) g.min_confidence = p->confidence();
    g.edges.push_back(p->key);
    for (int id : {p->a, p->b}) g.instances.push_back(id);
  }
  std::vector<ObservedGraph> out;
  for (auto& [root, g] : by_root) {
    sort_unique(g.instances);
    sort_unique(g.edges);
    for (int id : g.instances) {
      const Instance& x = frame.instances[node_of.at(id)];
      g.features.push_back(x.feature);
      g.centroid_px += x.retina_px;
    }
    g.centroid_px /= static_cast<double>(g.instances.size());
    sort_unique(g.features);
    out.push_back(std::move(g));
  }
  std::sort(out.begin(), out.end(), [](const ObservedGraph& a, const ObservedGraph& b) {
    return a.instances.front() < b.instances.front();
  });
  return out;
}

}  // namespace ontogeny::learning::proto_objects
