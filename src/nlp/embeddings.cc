// SPDX-License-Identifier: MIT
#include "lang2ltl/nlp/embeddings.hh"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstring>

#include "lang2ltl/core/error.hh"

namespace lang2ltl::nlp {

namespace {

float half_to_float(std::uint16_t h) {
  std::uint32_t sign = std::uint32_t{h & 0x8000u} << 16;
  std::uint32_t e = (h >> 10) & 0x1f, m = h & 0x3ff, bits;
  if (e == 0) {
    if (m == 0) {
      bits = sign;
    } else {  // subnormal
      int shift = 0;
      while (!(m & 0x400)) m <<= 1, ++shift;
      m &= 0x3ff;
      bits = sign | ((127 - 15 - shift + 1) << 23) | (m << 13);
    }
  } else if (e == 31) {
    bits = sign | 0x7f800000u | (m << 13);
  } else {
    bits = sign | ((e - 15 + 127) << 23) | (m << 13);
  }
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

std::uint16_t float_to_half(float f) {
  std::uint32_t x;
  std::memcpy(&x, &f, 4);
  std::uint32_t sign = (x >> 16) & 0x8000;
  int e = static_cast<int>((x >> 23) & 0xff) - 127 + 15;
  std::uint32_t m = x & 0x7fffff;
  if (e <= 0) return static_cast<std::uint16_t>(sign);
  if (e >= 31) return static_cast<std::uint16_t>(sign | 0x7c00);
  std::uint32_t h = sign | (static_cast<std::uint32_t>(e) << 10) | (m >> 13);
  if (m & 0x1000) ++h;
  return static_cast<std::uint16_t>(h);
}

struct mapping {
  void* base = MAP_FAILED;
  std::size_t size = 0;
  ~mapping() {
    if (base != MAP_FAILED) munmap(base, size);
  }
};

std::uint32_t get_u32(const unsigned char* p) {
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
         std::uint32_t{p[3]} << 24;
}

}  // namespace

int embeddings::find(std::string_view w) const {
  auto it = index_.find(w);
  return it == index_.end() ? -1 : it->second;
}

void embeddings::vector(int row, std::span<float> out) const {
  const std::uint16_t* v = data_ + static_cast<std::size_t>(row) * dim_;
  for (std::size_t k = 0; k < dim_; ++k) out[k] = half_to_float(v[k]);
}

float embeddings::cosine(int a, int b) const {
  const std::uint16_t* x = data_ + static_cast<std::size_t>(a) * dim_;
  const std::uint16_t* y = data_ + static_cast<std::size_t>(b) * dim_;
  float s = 0;
  for (std::size_t k = 0; k < dim_; ++k) s += half_to_float(x[k]) * half_to_float(y[k]);
  return s;
}

embeddings load_embeddings(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) report_io_error("cannot read word vectors '" + path + "' (run scripts/setup-lexicon.sh)");
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    ::close(fd);
    report_io_error("cannot stat '" + path + "'");
  }
  auto m = std::make_shared<mapping>();
  m->size = static_cast<std::size_t>(st.st_size);
  if (m->size > 0) m->base = ::mmap(nullptr, m->size, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  auto bad = [&](const std::string& why) -> void {
    throw error(error::kind::model, "word vectors '" + path + "': " + why);
  };
  if (m->base == MAP_FAILED) bad("cannot map");
  const auto* p = static_cast<const unsigned char*>(m->base);
  if (m->size < 20 || std::memcmp(p, "L2LVEC01", 8) != 0) bad("not an L2LVEC01 file");
  embeddings e;
  e.dim_ = get_u32(p + 8);
  e.count_ = get_u32(p + 12);
  std::size_t wbytes = get_u32(p + 16);
  std::size_t wpad = (4 - wbytes % 4) % 4;
  if (e.dim_ == 0 || e.dim_ > 4096 || 20 + wbytes + wpad + e.count_ * e.dim_ * 2 != m->size)
    bad("size does not match its header");
  std::string_view blob(reinterpret_cast<const char*>(p + 20), wbytes);
  e.words_.reserve(e.count_);
  e.index_.reserve(e.count_ * 2);
  std::size_t i = 0;
  while (i <= blob.size() && e.words_.size() < e.count_) {
    std::size_t j = blob.find('\n', i);
    if (j == std::string_view::npos) j = blob.size();
    std::string_view w = blob.substr(i, j - i);
    e.index_.emplace(w, static_cast<int>(e.words_.size()));
    e.words_.push_back(w);
    i = j + 1;
  }
  if (e.words_.size() != e.count_) bad("word list does not match the count");
  e.data_ = reinterpret_cast<const std::uint16_t*>(p + 20 + wbytes + wpad);
  e.storage_ = m;
  return e;
}

embeddings make_embeddings(std::vector<std::string> words, std::span<const float> rows,
                           std::size_t dim) {
  struct owned {
    std::vector<std::string> words;
    std::vector<std::uint16_t> data;
  };
  auto o = std::make_shared<owned>();
  o->words = std::move(words);
  o->data.resize(o->words.size() * dim);
  for (std::size_t r = 0; r < o->words.size(); ++r) {
    double n = 0;
    for (std::size_t k = 0; k < dim; ++k) n += double(rows[r * dim + k]) * rows[r * dim + k];
    n = std::sqrt(n);
    if (n == 0) n = 1;
    for (std::size_t k = 0; k < dim; ++k)
      o->data[r * dim + k] = float_to_half(static_cast<float>(rows[r * dim + k] / n));
  }
  embeddings e;
  e.dim_ = dim;
  e.count_ = o->words.size();
  for (const auto& w : o->words) {
    e.index_.emplace(std::string_view(w), static_cast<int>(e.words_.size()));
    e.words_.emplace_back(w);
  }
  e.data_ = o->data.data();
  e.storage_ = o;
  return e;
}

std::vector<std::uint16_t> cluster_words(const embeddings& e, std::size_t max_words, int k,
                                         int iterations, std::uint64_t seed) {
  const std::size_t n = std::min(max_words, e.num_words()), d = e.dim();
  std::vector<std::uint16_t> out(n, 0);
  if (n == 0 || k <= 0) return out;
  std::vector<float> x(n * d);
  for (std::size_t r = 0; r < n; ++r) e.vector(static_cast<int>(r), std::span<float>(&x[r * d], d));
  std::vector<float> c(static_cast<std::size_t>(k) * d);
  std::uint64_t s = seed * 0x9E3779B97F4A7C15ULL + 7;
  for (int j = 0; j < k; ++j) {
    s ^= s << 13, s ^= s >> 7, s ^= s << 17;
    std::size_t r = s % n;
    std::copy(&x[r * d], &x[r * d] + d, &c[static_cast<std::size_t>(j) * d]);
  }
  std::vector<double> acc(static_cast<std::size_t>(k) * d);
  std::vector<std::size_t> cnt(static_cast<std::size_t>(k));
  for (int it = 0; it < iterations; ++it) {
    for (std::size_t r = 0; r < n; ++r) {
      float best = -2;
      int arg = 0;
      for (int j = 0; j < k; ++j) {
        float dot = 0;
        const float* cj = &c[static_cast<std::size_t>(j) * d];
        for (std::size_t q = 0; q < d; ++q) dot += x[r * d + q] * cj[q];
        if (dot > best) best = dot, arg = j;
      }
      out[r] = static_cast<std::uint16_t>(arg);
    }
    std::fill(acc.begin(), acc.end(), 0.0);
    std::fill(cnt.begin(), cnt.end(), 0);
    for (std::size_t r = 0; r < n; ++r) {
      ++cnt[out[r]];
      for (std::size_t q = 0; q < d; ++q) acc[out[r] * d + q] += x[r * d + q];
    }
    for (int j = 0; j < k; ++j) {
      double norm = 0;
      for (std::size_t q = 0; q < d; ++q) norm += acc[j * d + q] * acc[j * d + q];
      norm = std::sqrt(norm);
      if (norm == 0) continue;  // empty cluster keeps its centre
      for (std::size_t q = 0; q < d; ++q) c[j * d + q] = static_cast<float>(acc[j * d + q] / norm);
    }
  }
  return out;
}

}  // namespace lang2ltl::nlp
