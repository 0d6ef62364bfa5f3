#include "rtcheck/analysis.h"

#include <algorithm>
#include <array>
#include <deque>
#include <set>
#include <tuple>
#include <utility>

namespace bondc::rtcheck {

namespace {

std::string_view prefix(Category c) {
  switch (c) {
    case Category::kHeap: return "heap allocation";
    case Category::kException: return "exception";
    case Category::kBlocking: return "blocking call";
    case Category::kRecursion: return "recursion";
    case Category::kVirtual: return "virtual call";
    case Category::kSuppression: return "suppression";
  }
  return "";
}

// Strongly connected components (Tarjan, iterative: call chains through
// Eigen are deep). Returns the component index of every function.
std::vector<int> components(const CallGraph& g, const std::vector<std::vector<int>>& out) {
  const int n = static_cast<int>(g.functions.size());
  std::vector<int> index(n, -1), low(n, 0), comp(n, -1), stack;
  std::vector<bool> on_stack(n, false);
  int next_index = 0, next_comp = 0;
  for (int root = 0; root < n; ++root) {
    if (index[root] >= 0) continue;
    std::vector<std::pair<int, std::size_t>> frames{{root, 0}};  // function, next out-edge
    index[root] = low[root] = next_index++;
    stack.push_back(root);
    on_stack[root] = true;
    while (!frames.empty()) {
      auto& [v, edge] = frames.back();
      if (edge < out[v].size()) {
        int w = g.calls[out[v][edge++]].callee;
        if (index[w] < 0) {
          index[w] = low[w] = next_index++;
          stack.push_back(w);
          on_stack[w] = true;
          frames.emplace_back(w, 0);
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      if (low[v] == index[v]) {
        int w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = false;
          comp[w] = next_comp;
        } while (w != v);
        ++next_comp;
      }
      int done = v;
      frames.pop_back();
      if (!frames.empty()) low[frames.back().first] = std::min(low[frames.back().first], low[done]);
    }
  }
  return comp;
}

class Analysis {
 public:
  explicit Analysis(const CallGraph& g) : g_(g), hazards_(g.hazards) {
    const std::size_t n = g.functions.size();
    out_.resize(n);
    in_.resize(n);
    for (std::size_t k = 0; k < g.calls.size(); ++k) {
      out_[g.calls[k].caller].push_back(static_cast<int>(k));
      in_[g.calls[k].callee].push_back(static_cast<int>(k));
    }
    find_entry_paths();
    add_recursion_hazards();
    summarise_system_code();
  }

  std::vector<Finding> findings() {
    for (const Hazard& h : hazards_) {
      if (!g_.functions[h.function].user_code) continue;
      add(h.category, std::string(prefix(h.category)) + ": " + h.what, h.where, h.function,
          {{h.label, h.where}});
    }
    for (const Call& call : g_.calls) {
      if (!g_.functions[call.caller].user_code || g_.functions[call.callee].user_code) continue;
      for (int c = 0; c < kNumCategories; ++c) {
        if (witness_[call.callee][c].kind == Witness::kNone) continue;
        std::vector<ChainLink> chain{{g_.functions[call.callee].name, call.where}};
        const Hazard& h = follow_witness(call.callee, c, chain);
        const Category category = static_cast<Category>(c);
        add(category, std::string(prefix(category)) + " in '" + g_.functions[call.callee].name + "': " + h.what,
            call.where, call.caller, chain);
      }
    }
    std::sort(found_.begin(), found_.end(), [](const Finding& a, const Finding& b) {
      return std::tie(a.where, a.category) < std::tie(b.where, b.category);
    });
    return std::move(found_);
  }

 private:
  struct Witness {
    enum Kind { kNone, kHazard, kCall } kind = kNone;
    int index = -1;
  };

  // Shortest paths from the entry points (breadth first): the call that
  // reached each function, and the entry it was reached from.
  void find_entry_paths() {
    parent_.assign(g_.functions.size(), -1);
    entry_.assign(g_.functions.size(), -1);
    std::deque<int> queue;
    for (int e : g_.entries) {
      if (entry_[e] >= 0) continue;
      entry_[e] = e;
      queue.push_back(e);
    }
    while (!queue.empty()) {
      int f = queue.front();
      queue.pop_front();
      for (int k : out_[f]) {
        int callee = g_.calls[k].callee;
        if (entry_[callee] >= 0) continue;
        entry_[callee] = entry_[f];
        parent_[callee] = k;
        queue.push_back(callee);
      }
    }
  }

  // One hazard per cycle, at its first call from user code (or its first
  // call when the whole cycle is system code).
  void add_recursion_hazards() {
    std::vector<int> comp = components(g_, out_);
    std::vector<int> size(g_.functions.size(), 0);
    for (int c : comp) ++size[c];
    std::vector<int> chosen(g_.functions.size(), -1);
    for (std::size_t k = 0; k < g_.calls.size(); ++k) {
      const Call& call = g_.calls[k];
      int c = comp[call.caller];
      if (c != comp[call.callee] || (size[c] == 1 && call.caller != call.callee)) continue;
      if (chosen[c] < 0 ||
          (!g_.functions[g_.calls[chosen[c]].caller].user_code && g_.functions[call.caller].user_code))
        chosen[c] = static_cast<int>(k);
    }
    for (int k : chosen) {
      if (k < 0) continue;
      const Call& call = g_.calls[k];
      hazards_.push_back({call.caller, Category::kRecursion, "call cycle " + cycle(call, comp),
                          g_.functions[call.callee].name, call.where});
    }
  }

  // "f -> g -> f" for a call f -> g on a cycle: the shortest way back from
  // g to f within the component.
  std::string cycle(const Call& closing, const std::vector<int>& comp) const {
    std::vector<int> back(g_.functions.size(), -2);
    std::deque<int> queue{closing.callee};
    back[closing.callee] = -1;
    while (!queue.empty() && back[closing.caller] == -2) {
      int f = queue.front();
      queue.pop_front();
      for (int k : out_[f]) {
        int w = g_.calls[k].callee;
        if (comp[w] != comp[f] || back[w] != -2) continue;
        back[w] = k;
        queue.push_back(w);
      }
    }
    std::vector<int> path;  // from closing.caller back to closing.callee
    for (int f = closing.caller; f != closing.callee; f = g_.calls[back[f]].caller) path.push_back(f);
    std::string text = g_.functions[closing.callee].name;
    for (auto it = path.rbegin(); it != path.rend(); ++it) text += " -> " + g_.functions[*it].name;
    return text + " -> " + g_.functions[closing.callee].name;
  }

  // For every system function and category: how it reaches a hazard through
  // system code alone (breadth first from the hazards, so the witnesses are
  // shortest and never circular).
  void summarise_system_code() {
    witness_.assign(g_.functions.size(), {});
    std::deque<std::pair<int, int>> queue;
    for (std::size_t h = 0; h < hazards_.size(); ++h) {
      const Hazard& hazard = hazards_[h];
      if (g_.functions[hazard.function].user_code) continue;
      Witness& w = witness_[hazard.function][static_cast<int>(hazard.category)];
      if (w.kind != Witness::kNone) continue;
      w = {Witness::kHazard, static_cast<int>(h)};
      queue.emplace_back(hazard.function, static_cast<int>(hazard.category));
    }
    while (!queue.empty()) {
      auto [f, c] = queue.front();
      queue.pop_front();
      for (int k : in_[f]) {
        int caller = g_.calls[k].caller;
        if (g_.functions[caller].user_code || witness_[caller][c].kind != Witness::kNone) continue;
        witness_[caller][c] = {Witness::kCall, k};
        queue.emplace_back(caller, c);
      }
    }
  }

  // Appends the way from `f` to its hazard of category `c` to `chain`.
  const Hazard& follow_witness(int f, int c, std::vector<ChainLink>& chain) const {
    for (;;) {
      const Witness& w = witness_[f][c];
      if (w.kind == Witness::kHazard) {
        const Hazard& h = hazards_[w.index];
        chain.push_back({h.label, h.where});
        return h;
      }
      const Call& call = g_.calls[w.index];
      chain.push_back({g_.functions[call.callee].name, call.where});
      f = call.callee;
    }
  }

  // The entry point, then each call on the way to `f`.
  std::vector<ChainLink> path_to(int f) const {
    std::vector<int> calls;
    for (int k = parent_[f]; k >= 0; k = parent_[g_.calls[k].caller]) calls.push_back(k);
    const Function& entry = g_.functions[entry_[f]];
    std::vector<ChainLink> path{{entry.name, entry.location}};
    for (auto it = calls.rbegin(); it != calls.rend(); ++it)
      path.push_back({g_.functions[g_.calls[*it].callee].name, g_.calls[*it].where});
    return path;
  }

  void add(Category c, std::string message, const Location& where, int function, const std::vector<ChainLink>& tail) {
    if (!reported_.insert({where, c}).second) return;
    std::vector<ChainLink> chain = path_to(function);
    chain.insert(chain.end(), tail.begin(), tail.end());
    found_.push_back({c, std::move(message), where, std::move(chain)});
  }

  const CallGraph& g_;
  std::vector<Hazard> hazards_;  // the graph's, plus recursion
  std::vector<std::vector<int>> out_, in_;
  std::vector<int> parent_, entry_;
  std::vector<std::array<Witness, kNumCategories>> witness_;
  std::set<std::pair<Location, Category>> reported_;
  std::vector<Finding> found_;
};

}  // namespace

std::vector<Finding> analyse(const CallGraph& graph) { return Analysis(graph).findings(); }

}  // namespace bondc::rtcheck
