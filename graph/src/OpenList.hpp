// The open list the roadmap's searches share (LazySearch.cpp, DistanceFront.cpp).
#pragma once

#include <itplan/graph/Roadmap.hpp>

#include <algorithm>
#include <utility>
#include <vector>

namespace itplan::graph {

// A 4-ary min-heap of (f, vertex): shallower than a binary heap, and a
// node's four children share a cache line, which is what popping reads.
class OpenList {
 public:
  using Entry = std::pair<double, VertexId>;
  bool empty() const { return heap_.empty(); }
  const Entry& top() const { return heap_.front(); }
  void clear() { heap_.clear(); }
  void push(Entry e) {
    std::size_t i = heap_.size();
    heap_.push_back(e);
    while (i > 0) {
      const std::size_t parent = (i - 1) / 4;
      if (!(e < heap_[parent])) break;
      heap_[i] = heap_[parent];
      i = parent;
    }
    heap_[i] = e;
  }
  Entry pop() {
    const Entry top = heap_.front();
    const Entry last = heap_.back();
    heap_.pop_back();
    const std::size_t n = heap_.size();
    if (n == 0) return top;
    std::size_t i = 0;
    for (;;) {
      const std::size_t first = 4 * i + 1;
      if (first >= n) break;
      std::size_t best = first;
      for (std::size_t c = first + 1; c < std::min(first + 4, n); ++c)
        if (heap_[c] < heap_[best]) best = c;
      if (!(heap_[best] < last)) break;
      heap_[i] = heap_[best];
      i = best;
    }
    heap_[i] = last;
    return top;
  }

 private:
  std::vector<Entry> heap_;
};

}  // namespace itplan::graph
