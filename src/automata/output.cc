// SPDX-License-Identifier: MIT
// HOA v1 and Graphviz printers.
#include <ostream>
#include <sstream>

#include "lang2ltl/automata/dot.hh"
#include "lang2ltl/automata/hoa.hh"

namespace lang2ltl::automata {

namespace {

std::string quoted(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    r += c;
  }
  r += '"';
  return r;
}

std::string hoa_label(const cube& c, std::size_t num_aps) {
  if (c.is_true()) return "t";
  std::string s;
  for (std::size_t i = 0; i < num_aps; ++i) {
    const letter bit = letter{1} << i;
    if (!((c.pos | c.neg) & bit)) continue;
    if (!s.empty()) s += '&';
    if (c.neg & bit) s += '!';
    s += std::to_string(i);
  }
  return s;
}

std::string marks_text(mark_set m, const char* open, const char* close, const char* sep) {
  if (m == 0) return "";
  std::string s = open;
  bool first = true;
  for (unsigned i = 0; i < 32; ++i) {
    if (!(m >> i & 1)) continue;
    if (!first) s += sep;
    first = false;
    s += std::to_string(i);
  }
  return s + close;
}

}  // namespace

void print_hoa(std::ostream& os, const tgba& a) {
  const unsigned k = a.num_acceptance_sets();
  os << "HOA: v1\n";
  os << "States: " << a.num_states() << "\n";
  os << "Start: " << a.initial() << "\n";
  os << "AP: " << a.aps().size();
  for (ltl::formula p : a.aps()) os << " " << quoted(p.ap_name());
  os << "\n";
  if (k == 0) {
    os << "acc-name: all\nAcceptance: 0 t\n";
  } else {
    if (k == 1) {
      os << "acc-name: Buchi\n";
    } else {
      os << "acc-name: generalized-Buchi " << k << "\n";
    }
    os << "Acceptance: " << k << " ";
    for (unsigned i = 0; i < k; ++i) os << (i ? "&" : "") << "Inf(" << i << ")";
    os << "\n";
  }
  os << "properties: trans-labels explicit-labels trans-acc\n";
  os << "--BODY--\n";
  for (std::uint32_t q = 0; q < a.num_states(); ++q) {
    os << "State: " << q;
    if (!a.state_name(q).empty()) os << " " << quoted(a.state_name(q));
    os << "\n";
    for (const edge& e : a.out(q)) {
      os << "[" << hoa_label(e.label, a.aps().size()) << "] " << e.dst;
      if (e.marks) os << " " << marks_text(e.marks, "{", "}", " ");
      os << "\n";
    }
  }
  os << "--END--\n";
}

std::string to_hoa(const tgba& a) {
  std::ostringstream os;
  print_hoa(os, a);
  return os.str();
}

std::string cube_to_string(const tgba& a, const cube& c) {
  if (c.is_true()) return "1";
  std::string s;
  for (std::size_t i = 0; i < a.aps().size(); ++i) {
    const letter bit = letter{1} << i;
    if (!((c.pos | c.neg) & bit)) continue;
    if (!s.empty()) s += " & ";
    if (c.neg & bit) s += '!';
    s += a.aps()[i].ap_name();
  }
  return s;
}

void print_dot(std::ostream& os, const tgba& a) {
  auto esc = [](const std::string& s) {
    std::string r;
    for (char c : s) {
      if (c == '"' || c == '\\') r += '\\';
      r += c;
    }
    return r;
  };
  os << "digraph \"tgba\" {\n  rankdir=LR;\n  node [shape=circle];\n";
  os << "  I [label=\"\", style=invis, width=0];\n  I -> " << a.initial() << ";\n";
  for (std::uint32_t q = 0; q < a.num_states(); ++q) {
    os << "  " << q << " [label=\"" << q;
    if (!a.state_name(q).empty()) os << "\\n" << esc(a.state_name(q));
    os << "\"];\n";
  }
  for (std::uint32_t q = 0; q < a.num_states(); ++q) {
    for (const edge& e : a.out(q)) {
      os << "  " << q << " -> " << e.dst << " [label=\"" << esc(cube_to_string(a, e.label))
         << marks_text(e.marks, "\\n{", "}", ",") << "\"];\n";
    }
  }
  os << "}\n";
}

std::string to_dot(const tgba& a) {
  std::ostringstream os;
  print_dot(os, a);
  return os.str();
}

}  // namespace lang2ltl::automata
