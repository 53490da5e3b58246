// SPDX-License-Identifier: MIT
#pragma once
/// \file
/// Model weights (model stage): named float32 tensors plus string metadata (configuration,
/// vocabularies), in the project's own binary format (docs/formats/weights.md), each tensor
/// stored as float32 or float16. Written by the libtorch trainer, read by the lean inference
/// path. Entry points: `load_weights`, `parse_weights`, `serialize_weights`, `ensemble_members`.

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lang2ltl::model {

/// The format version `serialize_weights` writes; `parse_weights` reads versions 1..this.
inline constexpr std::uint32_t weights_format_version = 1;

/// How a tensor's values lie in a file (the format's `dtype`); in memory they are float32.
enum class tensor_storage : std::uint32_t {
  float32 = 0,
  float16 = 1,  ///< IEEE 754 binary16, rounded to nearest even: half the bytes
};

/// A dense row-major float32 tensor.
struct tensor {
  std::vector<std::int64_t> shape;
  std::vector<float> data;
  /// How `serialize_weights` writes it (`parse_weights` sets what the file had). Values stored
  /// as float16 read back rounded to it.
  tensor_storage stored_as = tensor_storage::float32;

  std::int64_t numel() const noexcept;
  std::int64_t dim(std::size_t i) const { return shape.at(i); }
};

/// A model file's content.
struct weights {
  std::map<std::string, std::string> meta;
  std::map<std::string, tensor> tensors;

  /// The tensor called `name`, checked to have `shape`; throws error{kind::model} otherwise.
  const tensor& at(const std::string& name, std::span<const std::int64_t> shape) const;
  /// Metadata value; throws error{kind::model} when absent.
  const std::string& meta_at(const std::string& key) const;
  /// Integer metadata value; throws error{kind::model} when absent or not a number.
  int meta_int(const std::string& key) const;
  /// Sum of the tensors' element counts.
  std::int64_t num_parameters() const noexcept;
};

/// Reads a weights file's bytes; throws error{kind::model} on a bad magic, an unknown version,
/// or truncated data.
weights parse_weights(std::string_view bytes);

/// The file bytes for `w` (little-endian, version `weights_format_version`). Throws
/// error{kind::model} when a tensor stored as float16 holds a value float16 cannot (not
/// finite, or beyond ±65504).
std::string serialize_weights(const weights& w);

/// Marks every tensor of `w` to be stored as `storage`.
void store_as(weights& w, tensor_storage storage) noexcept;

/// IEEE 754 binary16 bits of `x`, rounded to nearest even (±inf beyond the range, NaN kept).
std::uint16_t float16_bits(float x) noexcept;
/// The float32 value of binary16 bits (exact).
float float16_value(std::uint16_t bits) noexcept;

/// Reads and parses a weights file; throws error{kind::io} when it cannot be read.
weights load_weights(const std::string& path);

/// Writes `serialize_weights(w)` to `path`; throws error{kind::io} on failure.
void save_weights(const weights& w, const std::string& path);

/// The members of an ensemble (metadata `ensemble` = K; member k's metadata and tensors under
/// "m{k}.", docs/formats/weights.md), moved out of `w`; weights without `ensemble` are their
/// own single member. Throws error{kind::model} on a bad size or a tensor of no member.
std::vector<weights> ensemble_members(weights&& w);

/// One ensemble of `members` (single models, in order); the top-level `model`, `split` and
/// `program_vocab` repeat member 0's. Throws error{kind::model} when `members` is empty, holds
/// an ensemble, or member 0 lacks one of those keys.
weights make_ensemble(std::vector<weights> members);

/// The network (1 - t)·a + t·b, tensor by tensor, for two points of one training run (`b`
/// fine-tuned from `a`: weight averaging). `b` may read more source words than `a` (appended
/// to `a`'s `source_vocab`, as fine-tuning does): their rows, past `a`'s, are `b`'s. Metadata
/// and storage are `b`'s, with `averaged` added ("A_WEIGHT B_WEIGHT"). Throws
/// error{kind::model} unless both are single translator networks whose vocabularies and
/// shapes agree so.
weights average_networks(const weights& a, weights b, float t = 0.5f);

}  // namespace lang2ltl::model
