// SPDX-License-Identifier: MIT
#include "lang2ltl/model/weights.hh"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "lang2ltl/core/error.hh"

namespace lang2ltl::model {

static_assert(std::endian::native == std::endian::little, "the weights format is little-endian");

namespace {

constexpr char magic_[4] = {'L', '2', 'L', 'W'};

[[noreturn]] void report_model_error(const std::string& what) {
  throw error(error::kind::model, "weights: " + what);
}

struct reader {
  std::string_view b;
  std::size_t pos = 0;

  void need(std::size_t n) const {
    if (b.size() - pos < n) report_model_error("truncated file");
  }
  std::uint32_t u32() {
    need(4);
    std::uint32_t v;
    std::memcpy(&v, b.data() + pos, 4);
    pos += 4;
    return v;
  }
  std::string str() {
    auto n = u32();
    need(n);
    std::string s(b.substr(pos, n));
    pos += n;
    return s;
  }
};

void put_u32(std::string& out, std::uint32_t v) {
  char buf[4];
  std::memcpy(buf, &v, 4);
  out.append(buf, 4);
}

void put_str(std::string& out, std::string_view s) {
  put_u32(out, static_cast<std::uint32_t>(s.size()));
  out.append(s);
}

}  // namespace

std::uint16_t float16_bits(float x) noexcept {
  const auto u = std::bit_cast<std::uint32_t>(x);
  const auto sign = static_cast<std::uint16_t>((u >> 16) & 0x8000u);
  const std::uint32_t magnitude = u & 0x7fffffffu;
  if (magnitude >= 0x7f800000u) return sign | (magnitude > 0x7f800000u ? 0x7e00u : 0x7c00u);
  const int exponent = static_cast<int>(magnitude >> 23) - 127;
  if (exponent < -25) return sign;  // below half the least subnormal (float32 subnormals too)
  const std::uint32_t significand = (magnitude & 0x7fffffu) | 0x800000u;  // 24 bits
  // binary16 keeps 11 significant bits of a normal value; a subnormal's unit is 2^-24
  const int dropped = exponent >= -14 ? 13 : 13 + (-14 - exponent);
  std::uint32_t kept = significand >> dropped;
  const std::uint32_t rest = significand & ((1u << dropped) - 1);
  const std::uint32_t halfway = 1u << (dropped - 1);
  if (rest > halfway || (rest == halfway && (kept & 1u))) ++kept;
  if (exponent < -14) return static_cast<std::uint16_t>(sign | kept);  // 0x400 is the least normal
  std::uint32_t biased = static_cast<std::uint32_t>(exponent + 15);
  if (kept == 0x800u) {  // rounding carried into the exponent
    kept = 0x400u;
    ++biased;
  }
  if (biased >= 31) return sign | 0x7c00u;
  return static_cast<std::uint16_t>(sign | (biased << 10) | (kept & 0x3ffu));
}

float float16_value(std::uint16_t bits) noexcept {
  const std::uint32_t sign = static_cast<std::uint32_t>(bits & 0x8000u) << 16;
  const std::uint32_t biased = (bits >> 10) & 0x1fu;
  const std::uint32_t fraction = bits & 0x3ffu;
  if (biased == 31) return std::bit_cast<float>(sign | 0x7f800000u | (fraction << 13));
  if (biased == 0) {
    const float v = std::ldexp(static_cast<float>(fraction), -24);
    return sign ? -v : v;
  }
  return std::bit_cast<float>(sign | ((biased + 112u) << 23) | (fraction << 13));
}

void store_as(weights& w, tensor_storage storage) noexcept {
  for (auto& [name, t] : w.tensors) t.stored_as = storage;
}

std::int64_t tensor::numel() const noexcept {
  std::int64_t n = 1;
  for (auto d : shape) n *= d;
  return n;
}

const tensor& weights::at(const std::string& name, std::span<const std::int64_t> shape) const {
  auto it = tensors.find(name);
  if (it == tensors.end()) report_model_error("missing tensor '" + name + "'");
  if (!std::equal(shape.begin(), shape.end(), it->second.shape.begin(), it->second.shape.end())) {
    std::string want, got;
    for (auto d : shape) want += std::to_string(d) + " ";
    for (auto d : it->second.shape) got += std::to_string(d) + " ";
    report_model_error("tensor '" + name + "' has shape [" + got + "], expected [" + want + "]");
  }
  return it->second;
}

const std::string& weights::meta_at(const std::string& key) const {
  auto it = meta.find(key);
  if (it == meta.end()) report_model_error("missing metadata '" + key + "'");
  return it->second;
}

int weights::meta_int(const std::string& key) const {
  const auto& v = meta_at(key);
  try {
    std::size_t used = 0;
    int x = std::stoi(v, &used);
    if (used == v.size()) return x;
  } catch (const std::exception&) {
  }
  report_model_error("metadata '" + key + "' is not an integer: " + v);
}

std::int64_t weights::num_parameters() const noexcept {
  std::int64_t n = 0;
  for (const auto& [k, t] : tensors) n += t.numel();
  return n;
}

weights parse_weights(std::string_view bytes) {
  reader r{bytes};
  r.need(4);
  if (std::memcmp(bytes.data(), magic_, 4) != 0) report_model_error("not a lang2ltl weights file");
  r.pos = 4;
  auto version = r.u32();
  if (version < 1 || version > weights_format_version)
    report_model_error("unsupported format_version " + std::to_string(version));
  weights w;
  auto n_meta = r.u32();
  for (std::uint32_t i = 0; i < n_meta; ++i) {
    auto k = r.str();
    w.meta[k] = r.str();
  }
  auto n_tensors = r.u32();
  for (std::uint32_t i = 0; i < n_tensors; ++i) {
    auto name = r.str();
    auto ndim = r.u32();
    if (ndim > 8) report_model_error("tensor '" + name + "' has too many dimensions");
    tensor t;
    for (std::uint32_t d = 0; d < ndim; ++d) t.shape.push_back(r.u32());
    auto dtype = r.u32();
    if (dtype > static_cast<std::uint32_t>(tensor_storage::float16))
      report_model_error("tensor '" + name + "': unknown dtype " + std::to_string(dtype));
    t.stored_as = static_cast<tensor_storage>(dtype);
    auto n = static_cast<std::size_t>(t.numel());
    t.data.resize(n);
    if (t.stored_as == tensor_storage::float32) {
      r.need(n * 4);
      std::memcpy(t.data.data(), bytes.data() + r.pos, n * 4);
      r.pos += n * 4;
    } else {
      r.need(n * 2);
      for (std::size_t i = 0; i < n; ++i) {
        std::uint16_t h;
        std::memcpy(&h, bytes.data() + r.pos + 2 * i, 2);
        t.data[i] = float16_value(h);
      }
      r.pos += n * 2;
    }
    w.tensors.emplace(std::move(name), std::move(t));
  }
  if (r.pos != bytes.size()) report_model_error("trailing bytes after the last tensor");
  return w;
}

std::string serialize_weights(const weights& w) {
  std::string out(magic_, 4);
  put_u32(out, weights_format_version);
  put_u32(out, static_cast<std::uint32_t>(w.meta.size()));
  for (const auto& [k, v] : w.meta) {
    put_str(out, k);
    put_str(out, v);
  }
  put_u32(out, static_cast<std::uint32_t>(w.tensors.size()));
  for (const auto& [name, t] : w.tensors) {
    put_str(out, name);
    put_u32(out, static_cast<std::uint32_t>(t.shape.size()));
    for (auto d : t.shape) put_u32(out, static_cast<std::uint32_t>(d));
    put_u32(out, static_cast<std::uint32_t>(t.stored_as));
    if (t.stored_as == tensor_storage::float32) {
      out.append(reinterpret_cast<const char*>(t.data.data()), t.data.size() * 4);
      continue;
    }
    for (float x : t.data) {
      if (!(std::abs(x) <= 65504.0f))
        report_model_error("tensor '" + name + "' holds " + std::to_string(x) + ", which float16 cannot store");
      const std::uint16_t h = float16_bits(x);
      char buf[2];
      std::memcpy(buf, &h, 2);
      out.append(buf, 2);
    }
  }
  return out;
}

weights load_weights(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw error(error::kind::io, "cannot open model file '" + path + "'");
  const auto size = static_cast<std::streamoff>(in.tellg());
  std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(size, 0)), '\0');
  in.seekg(0);
  if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size())))
    throw error(error::kind::io, "cannot read model file '" + path + "'");
  try {
    return parse_weights(bytes);
  } catch (const error& e) {
    throw error(e.which(), path + ": " + e.what());
  }
}

void save_weights(const weights& w, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  auto bytes = serialize_weights(w);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw error(error::kind::io, "cannot write model file '" + path + "'");
}

std::vector<weights> ensemble_members(weights&& w) {
  std::vector<weights> out;
  if (w.meta.find("ensemble") == w.meta.end()) {
    out.push_back(std::move(w));
    return out;
  }
  const int k = w.meta_int("ensemble");
  if (k < 1 || k > 64) throw error(error::kind::model, "weights: bad ensemble size");
  out.resize(static_cast<std::size_t>(k));
  // member k's keys are "m{k}.REST"; -1 for a key of no member
  auto member_of = [&](const std::string& name, std::string& rest) -> int {
    if (name.size() < 3 || name[0] != 'm') return -1;
    auto dot = name.find('.');
    if (dot == std::string::npos || dot == 1) return -1;
    int m = 0;
    for (std::size_t i = 1; i < dot; ++i) {
      if (name[i] < '0' || name[i] > '9') return -1;
      m = m * 10 + (name[i] - '0');
    }
    if (m >= k) return -1;
    rest = name.substr(dot + 1);
    return m;
  };
  std::string rest;
  for (auto& [key, value] : w.meta)
    if (int m = member_of(key, rest); m >= 0) out[static_cast<std::size_t>(m)].meta[rest] = std::move(value);
  for (auto& [name, t] : w.tensors) {
    int m = member_of(name, rest);
    if (m < 0) throw error(error::kind::model, "weights: ensemble tensor " + name + " names no member");
    out[static_cast<std::size_t>(m)].tensors[rest] = std::move(t);
  }
  return out;
}

weights make_ensemble(std::vector<weights> members) {
  if (members.empty()) throw error(error::kind::model, "weights: an ensemble needs a member");
  weights out;
  for (const char* key : {"model", "split", "program_vocab"}) out.meta[key] = members[0].meta_at(key);
  for (std::size_t k = 0; k < members.size(); ++k) {
    if (members[k].meta.count("ensemble"))
      throw error(error::kind::model, "weights: an ensemble member is itself an ensemble");
    std::string pre = "m";  // built by appends: GCC 12's -Wrestrict misfires on "m" + s + "."
    pre += std::to_string(k);
    pre += '.';
    for (auto& [key, v] : members[k].meta) out.meta[pre + key] = std::move(v);
    for (auto& [name, t] : members[k].tensors) out.tensors[pre + name] = std::move(t);
  }
  out.meta["ensemble"] = std::to_string(members.size());
  return out;
}

weights average_networks(const weights& a, weights b, float t) {
  for (const weights* w : {&a, static_cast<const weights*>(&b)})
    if (w->meta.count("ensemble") || !w->meta.count("source_vocab") || !w->meta.count("program_vocab"))
      throw error(error::kind::model, "weights: averaging needs two single translator networks");
  const std::string& va = a.meta.at("source_vocab");
  const std::string& vb = b.meta.at("source_vocab");
  const bool extends = vb.rfind(va, 0) == 0 &&  // whole lines: "go" is no prefix of "gone"
                       (va.empty() || va.back() == '\n' || vb.size() == va.size() || vb[va.size()] == '\n');
  if (!extends || a.meta.at("program_vocab") != b.meta.at("program_vocab"))
    throw error(error::kind::model,
                "weights: averaging needs the second network's vocabularies to extend the first's");
  const auto lines = [](const std::string& v) {
    // one word per line, the last line ended or not
    return static_cast<std::int64_t>(std::count(v.begin(), v.end(), '\n') +
                                     (v.empty() || v.back() == '\n' ? 0 : 1));
  };
  const std::int64_t words_a = lines(va), words_b = lines(vb);
  if (a.tensors.size() != b.tensors.size())
    throw error(error::kind::model, "weights: averaging networks of different tensors");
  for (auto& [name, tb] : b.tensors) {
    const auto it = a.tensors.find(name);
    if (it == a.tensors.end()) throw error(error::kind::model, "weights: averaging: the first network has no " + name);
    const tensor& ta = it->second;
    // the same shape, or one row per source word in both (b's extra rows: its extra words)
    const bool fits = ta.shape == tb.shape ||
                      (ta.shape.size() == tb.shape.size() && ta.shape.size() >= 2 &&
                       ta.shape[0] == words_a && tb.shape[0] == words_b &&
                       std::equal(ta.shape.begin() + 1, ta.shape.end(), tb.shape.begin() + 1));
    if (!fits) throw error(error::kind::model, "weights: averaging: " + name + " differs in shape");
    for (std::size_t i = 0; i < ta.data.size(); ++i) tb.data[i] = (1 - t) * ta.data[i] + t * tb.data[i];
  }
  b.meta["averaged"] = std::to_string(1 - t) + " " + std::to_string(t);
  return b;
}

}  // namespace lang2ltl::model
