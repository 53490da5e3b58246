// SPDX-License-Identifier: MIT
// Printers for the LBT and infix syntaxes. Both walk the formula with an explicit stack, so
// that deep formulas built programmatically cannot overflow the call stack.
#include "lang2ltl/ltl/print.hh"

#include "ascii.hh"

#include <cstring>
#include <ostream>
#include <string_view>
#include <vector>

namespace lang2ltl::ltl {
namespace {

bool is_word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'
         || c == '.';
}

using detail::iequal;

void write_quoted(std::string& out, std::string_view name) {
  out.push_back('"');
  for (char c : name) {
    if (c == '"' || c == '\\')
      out.push_back('\\');
    out.push_back(c);
  }
  out.push_back('"');
}

// One step of the explicit-stack printers: a formula to print, or literal text.
struct item {
  formula f;
  const char* text;  // non-null: literal
  bool top;
};

}  // namespace

bool is_bare_lbt_name(std::string_view name) noexcept {
  if (name.empty())
    return false;
  const char c = name[0];
  if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '.'))
    return false;
  for (char x : name) {
    if (!is_word_char(x))
      return false;
  }
  return !(name.size() == 1 && std::strchr("eitfXFGUVRWM", c) != nullptr);
}

bool is_bare_infix_name(std::string_view name) noexcept {
  // Spot's rule (print.cc is_bare_word), plus the keywords Spot forgets (V, xor, first_match).
  if (name.empty())
    return false;
  const char c = name[0];
  if (c == 'F' || c == 'G' || c == 'X')
    return false;
  if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '.'))
    return false;
  for (char x : name) {
    if (!is_word_char(x))
      return false;
  }
  if (name.size() == 1 && std::strchr("UWMRSV", c) != nullptr)
    return false;
  if (iequal(name, "true") || iequal(name, "false"))
    return false;
  if (name == "xor" || name == "first_match")
    return false;
  return true;
}

std::string to_lbt(formula root) {
  std::string out;
  std::vector<item> todo{{root, nullptr, true}};
  bool first = true;
  while (!todo.empty()) {
    const item it = todo.back();
    todo.pop_back();
    if (!first)
      out.push_back(' ');
    first = false;
    if (it.text != nullptr) {
      out += it.text;
      continue;
    }
    const formula f = it.f;
    const auto ch = f.children();
    switch (f.kind()) {
      case op::ff:
        out += 'f';
        break;
      case op::tt:
        out += 't';
        break;
      case op::ap:
        if (is_bare_lbt_name(f.ap_name())) {
          out += f.ap_name();
        } else {
          write_quoted(out, f.ap_name());
        }
        break;
      case op::Not:
        out += '!';
        break;
      case op::X:
        out += 'X';
        break;
      case op::F:
        out += 'F';
        break;
      case op::G:
        out += 'G';
        break;
      case op::Xor:
        out += '^';
        break;
      case op::Implies:
        out += 'i';
        break;
      case op::Equiv:
        out += 'e';
        break;
      case op::U:
        out += 'U';
        break;
      case op::R:
        out += 'V';
        break;
      case op::W:
        out += 'W';
        break;
      case op::M:
        out += 'M';
        break;
      case op::And:
      case op::Or: {
        // Right-nested binary: sym c0 sym c1 ... sym c(n-2) c(n-1).
        const char* sym = f.kind() == op::And ? "&" : "|";
        out += sym;
        todo.push_back({ch[ch.size() - 1], nullptr, false});
        for (std::size_t i = ch.size() - 1; i-- > 0;) {
          todo.push_back({ch[i], nullptr, false});
          if (i > 0)
            todo.push_back({formula(), sym, false});
        }
        continue;
      }
    }
    for (std::size_t i = ch.size(); i-- > 0;) todo.push_back({ch[i], nullptr, false});
  }
  return out;
}

void print_lbt(std::ostream& os, formula f) {
  os << to_lbt(f);
}

std::string to_infix(formula root) {
  std::string out;
  std::vector<item> todo{{root, nullptr, true}};
  while (!todo.empty()) {
    const item it = todo.back();
    todo.pop_back();
    if (it.text != nullptr) {
      out += it.text;
      continue;
    }
    const formula f = it.f;
    const auto ch = f.children();
    // As Spot: parenthesize every non-top operand that has two or more operands.
    const bool par = !it.top && ch.size() > 1;
    if (par) {
      out.push_back('(');
      todo.push_back({formula(), ")", false});
    }
    const char* sep = nullptr;
    switch (f.kind()) {
      case op::ff:
        out += '0';
        break;
      case op::tt:
        out += '1';
        break;
      case op::ap:
        if (is_bare_infix_name(f.ap_name())) {
          out += f.ap_name();
        } else {
          write_quoted(out, f.ap_name());
        }
        break;
      case op::Not:
      case op::X:
      case op::F:
      case op::G: {
        out += f.kind() == op::Not ? "!" : f.kind() == op::X ? "X" : f.kind() == op::F ? "F" : "G";
        // A constant operand needs parentheses: `X1` would read as a proposition.
        if (ch[0].is_constant()) {
          out += ch[0].is_tt() ? "(1)" : "(0)";
        } else {
          todo.push_back({ch[0], nullptr, false});
        }
        continue;
      }
      case op::Xor:
        sep = " xor ";
        break;
      case op::Implies:
        sep = " -> ";
        break;
      case op::Equiv:
        sep = " <-> ";
        break;
      case op::U:
        sep = " U ";
        break;
      case op::R:
        sep = " R ";
        break;
      case op::W:
        sep = " W ";
        break;
      case op::M:
        sep = " M ";
        break;
      case op::And:
        sep = " & ";
        break;
      case op::Or:
        sep = " | ";
        break;
    }
    if (sep != nullptr) {
      for (std::size_t i = ch.size(); i-- > 0;) {
        todo.push_back({ch[i], nullptr, false});
        if (i > 0)
          todo.push_back({formula(), sep, false});
      }
    }
  }
  return out;
}

void print_infix(std::ostream& os, formula f) {
  os << to_infix(f);
}

}  // namespace lang2ltl::ltl
