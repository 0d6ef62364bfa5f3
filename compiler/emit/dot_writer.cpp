#include "emit/dot_writer.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <set>
#include <vector>

extern char** environ;

namespace bondc {
namespace {

std::string quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

std::string node_id(int e) { return "n" + std::to_string(e); }

std::string label(const ir::Element& el) {
  std::string leaf = el.name.substr(el.name.rfind('.') + 1);
  if (ir::is_junction(el.kind)) return ir::kind_name(el.kind);
  if (el.kind == ir::ElementKind::kPort) return leaf;
  return std::string(ir::display_kind(el)) + ":" + leaf;
}

}  // namespace

void write_dot(std::ostream& out, const ir::Graph& g, const Causality* c) {
  std::set<int> derivative, loop_resistors, loop_bonds;
  if (c) {
    derivative.insert(c->derivative.begin(), c->derivative.end());
    for (const auto& loop : c->algebraic_loops) {
      loop_resistors.insert(loop.resistor);
      loop_bonds.insert(loop.bonds.begin(), loop.bonds.end());
    }
  }
  out << "// bond graph of model " << g.model << ", drawn by bondc\n";
  out << "digraph " << quote(g.model) << " {\n";
  out << "  graph [rankdir=LR, fontname=\"Helvetica\", labelloc=t, label=" << quote("model " + g.model) << "];\n";
  out << "  node [shape=plaintext, fontname=\"Helvetica\", fontsize=14, margin=0.05];\n";
  out << "  edge [fontname=\"Helvetica\", fontsize=9, arrowsize=0.9];\n";

  // Elements grouped by the instance they came from; nested clusters.
  std::map<int, std::vector<int>> members;
  for (std::size_t e = 0; e < g.elements.size(); ++e) members[g.elements[e].instance].push_back(static_cast<int>(e));
  std::map<int, std::vector<int>> children;
  for (std::size_t i = 0; i < g.instances.size(); ++i) children[g.instances[i].parent].push_back(static_cast<int>(i));

  auto write_node = [&](int e, const std::string& pad) {
    const ir::Element& el = g.elements[static_cast<std::size_t>(e)];
    out << pad << node_id(e) << " [label=" << quote(label(el));
    std::string tip = el.name;
    if (ir::is_junction(el.kind)) out << ", xlabel=" << quote(el.name.substr(el.name.rfind('.') + 1)) << ", fontsize=18";
    if (el.kind == ir::ElementKind::kPort) out << ", shape=circle, width=0.3, fontsize=11";
    if (derivative.count(e)) {
      out << ", shape=box, style=\"rounded,filled\", fillcolor=\"#f6c4c4\", color=\"#b22222\"";
      tip += " (derivative causality)";
    } else if (loop_resistors.count(e)) {
      out << ", shape=box, style=\"rounded,filled\", fillcolor=\"#fde0b8\", color=\"#d2691e\"";
      tip += " (algebraic loop)";
    }
    out << ", tooltip=" << quote(tip) << "];\n";
  };

  std::function<void(int, int)> write_cluster = [&](int inst, int depth) {
    std::string pad(static_cast<std::size_t>(2 + 2 * depth), ' ');
    if (inst >= 0) {
      const ir::Instance& in = g.instances[static_cast<std::size_t>(inst)];
      out << std::string(static_cast<std::size_t>(2 * depth), ' ') << "subgraph " << quote("cluster_" + std::to_string(inst))
          << " {\n";
      out << pad << "label=" << quote(in.name.substr(in.name.rfind('.') + 1) + " : " + in.model)
          << "; style=\"rounded,dashed\"; color=\"#7f7f7f\"; fontsize=11;\n";
    }
    for (int e : members[inst]) write_node(e, pad);
    for (int child : children[inst]) write_cluster(child, depth + 1);
    if (inst >= 0) out << std::string(static_cast<std::size_t>(2 * depth), ' ') << "}\n";
  };
  write_cluster(-1, 0);

  for (std::size_t i = 0; i < g.bonds.size(); ++i) {
    const ir::Bond& b = g.bonds[i];
    int id = static_cast<int>(i);
    // The half-arrow shows the power direction; the stroke (tee) the end
    // that receives the effort.
    int stroke = c ? c->stroke_element(g, id) : -1;
    bool stroke_head = stroke >= 0 && stroke == b.head;
    bool stroke_tail = stroke >= 0 && stroke == b.tail;
    out << "  " << node_id(b.tail) << " -> " << node_id(b.head) << " [label=" << quote(b.name + (b.dim > 1 ? " [" + std::to_string(b.dim) + "]" : ""));
    out << ", arrowhead=" << (stroke_head ? "\"lveetee\"" : "\"lvee\"");
    if (stroke_tail) out << ", dir=both, arrowtail=\"tee\"";
    std::string color = loop_bonds.count(id) ? "#d2691e" : "black";
    if (b.dim > 1)
      out << ", color=" << quote(color + ":invis:" + color);
    else
      out << ", color=" << quote(color);
    if (loop_bonds.count(id)) out << ", penwidth=2";
    out << "];\n";
  }
  out << "}\n";
}

std::optional<std::string> render_with_graphviz(const std::string& dot_text, const std::string& output) {
  std::string ext = std::filesystem::path(output).extension().string();
  if (!ext.empty()) ext = ext.substr(1);
  static const std::set<std::string> kFormats = {"svg", "png", "pdf", "ps", "jpg"};
  if (!kFormats.count(ext)) return "cannot tell the output format from '" + output + "'; use .dot, .svg, .png or .pdf";
  std::string tmp = output + ".tmp.dot";
  {
    std::ofstream f(tmp);
    f << dot_text;
    if (!f) return "cannot write '" + tmp + "'";
  }
  std::string format = "-T" + ext;
  std::string out_flag = "-o" + output;
  std::vector<char*> argv = {const_cast<char*>("dot"), format.data(), out_flag.data(), tmp.data(), nullptr};
  pid_t pid;
  int rc = posix_spawnp(&pid, "dot", nullptr, nullptr, argv.data(), environ);
  if (rc != 0) {
    std::remove(tmp.c_str());
    return "cannot run Graphviz 'dot' (" + std::string(std::strerror(rc)) +
           "); install the 'graphviz' package, or write a .dot file instead";
  }
  int status = 0;
  waitpid(pid, &status, 0);
  std::remove(tmp.c_str());
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return "Graphviz 'dot' failed to render '" + output + "'";
  return std::nullopt;
}

}  // namespace bondc
