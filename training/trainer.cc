// SPDX-License-Identifier: MIT
// The libtorch side of the lifted translator: the network (mirroring model/seq2seq.hh), the
// training loop (length-bucketed batches, seeded, resumable checkpoints, progress bar) and the
// export to our weights format. The only translation unit that includes torch.
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>

#include "lang2ltl/automata/equivalence.hh"
#include "lang2ltl/core/error.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/model/weights.hh"
#include "lang2ltl/nlp/lifted_translator.hh"
#include "lang2ltl/nlp/pattern_classifier.hh"
#include "lang2ltl/nlp/word_table.hh"
#include "lifted_corpus.hh"
#include "macro_factors.hh"
#include "oov_map.hh"
#include "train_lifted.hh"

namespace lang2ltl::training {

namespace {

namespace fs = std::filesystem;

struct net_config {
  int vocab_in, vocab_out, emb, enc_hidden, enc_layers, dec_hidden, dec_layers;
  float dropout;
  /// (vocab_out, K): row t averages or sums token t's factors (macro_factors.hh); undefined:
  /// every output token has its own embedding and output row.
  torch::Tensor factors = {};
  bool factors_summed = false;  ///< sums of factors (else averages)
};

// The factor matrix of macro_factors(): row t holds 1/k (average) or 1 at each of token t's k
// factors.
torch::Tensor factor_matrix(bool average, bool operators_as_tokens) {
  const auto pf = macro_factors(operators_as_tokens);
  auto m = torch::zeros({static_cast<std::int64_t>(pf.of_token.size()),
                         static_cast<std::int64_t>(pf.names.size())});
  for (std::size_t t = 0; t < pf.of_token.size(); ++t)
    for (int f : pf.of_token[t])
      m[static_cast<std::int64_t>(t)][f] = average ? 1.0 / static_cast<double>(pf.of_token[t].size()) : 1.0;
  return m;
}

// Tensor names and shapes: the table of docs/formats/weights.md.
struct lifted_net_impl : torch::nn::Module {
  net_config c;
  torch::nn::Embedding enc_emb{nullptr}, dec_emb{nullptr};
  torch::nn::GRU enc{nullptr}, dec{nullptr};
  torch::nn::Linear bridge{nullptr}, attn{nullptr}, combine{nullptr}, out{nullptr};
  torch::nn::Dropout drop{nullptr};
  // factored output (c.factors defined): per-factor embeddings, output rows and biases; the
  // tokens' own are the factor matrix times these (exported that way, so inference is unchanged)
  torch::Tensor factors, factor_emb, factor_out_w, factor_out_b;

  bool factored() const { return factors.defined(); }
  torch::Tensor dec_embedding() const { return factored() ? factors.mm(factor_emb) : dec_emb->weight; }
  torch::Tensor out_weight() const { return factored() ? factors.mm(factor_out_w) : out->weight; }
  torch::Tensor out_bias() const { return factored() ? factors.mv(factor_out_b) : out->bias; }

  explicit lifted_net_impl(const net_config& cfg) : c(cfg) {
    using namespace torch::nn;
    enc_emb = register_module("enc_embedding", Embedding(EmbeddingOptions(c.vocab_in, c.emb)));
    if (c.factors.defined()) {
      const auto k = c.factors.size(1);
      const double bound = 1.0 / std::sqrt(static_cast<double>(c.dec_hidden));
      factors = register_buffer("factors", c.factors.clone());
      // Sums start at zero, so that a factor no target trains adds nothing to a token's score
      // or embedding; averages start as the plain layers do (from zero they learn too slowly:
      // each factor gets 1/k of its token's gradient).
      if (c.factors_summed) {
        factor_emb = register_parameter("factor_embedding", torch::zeros({k, c.emb}));
        factor_out_w = register_parameter("factor_out_weight", torch::zeros({k, c.dec_hidden}));
        factor_out_b = register_parameter("factor_out_bias", torch::zeros({k}));
      } else {
        factor_emb = register_parameter("factor_embedding", torch::randn({k, c.emb}));
        factor_out_w = register_parameter("factor_out_weight",
                                          torch::empty({k, c.dec_hidden}).uniform_(-bound, bound));
        factor_out_b = register_parameter("factor_out_bias", torch::empty({k}).uniform_(-bound, bound));
      }
    } else {
      dec_emb = register_module("dec_embedding", Embedding(EmbeddingOptions(c.vocab_out, c.emb)));
    }
    enc = register_module("enc_gru", GRU(GRUOptions(c.emb, c.enc_hidden)
                                             .num_layers(c.enc_layers)
                                             .bidirectional(true)
                                             .batch_first(true)
                                             .dropout(c.enc_layers > 1 ? c.dropout : 0.0)));
    dec = register_module("dec_gru", GRU(GRUOptions(c.emb, c.dec_hidden)
                                             .num_layers(c.dec_layers)
                                             .batch_first(true)
                                             .dropout(c.dec_layers > 1 ? c.dropout : 0.0)));
    bridge = register_module("bridge", Linear(2 * c.enc_hidden, c.dec_hidden));
    attn = register_module("attn", Linear(LinearOptions(c.dec_hidden, 2 * c.enc_hidden).bias(false)));
    combine = register_module("combine", Linear(c.dec_hidden + 2 * c.enc_hidden, c.dec_hidden));
    if (!c.factors.defined()) out = register_module("out", Linear(c.dec_hidden, c.vocab_out));
    drop = register_module("drop", Dropout(c.dropout));
  }

  // src: (B, Ts) int64, 0-padded; src_len: (B) int64 on CPU; tgt_in: (B, Tt). -> (B, Tt, V)
  torch::Tensor forward(const torch::Tensor& src, const torch::Tensor& src_len,
                        const torch::Tensor& tgt_in) {
    namespace rnn = torch::nn::utils::rnn;
    const auto Ts = src.size(1);
    auto e = drop(enc_emb(src));
    auto packed = rnn::pack_padded_sequence(e, src_len, /*batch_first=*/true,
                                            /*enforce_sorted=*/false);
    auto [out_packed, hn] = enc->forward_with_packed_input(packed);
    auto mem = std::get<0>(rnn::pad_packed_sequence(out_packed, true, 0.0, Ts));
    auto last = torch::cat({hn[hn.size(0) - 2], hn[hn.size(0) - 1]}, 1);
    auto h0 = torch::tanh(bridge(last)).unsqueeze(0).repeat({c.dec_layers, 1, 1}).contiguous();
    auto d = drop(factored() ? torch::embedding(dec_embedding(), tgt_in) : dec_emb(tgt_in));
    auto dout = std::get<0>(dec(d, h0));
    auto q = attn(dout);
    auto scores = torch::bmm(q, mem.transpose(1, 2));
    scores = scores.masked_fill((src == 0).unsqueeze(1), -1e9);
    auto alpha = torch::softmax(scores, -1);
    auto ctx = torch::bmm(alpha, mem);
    auto o = torch::tanh(combine(drop(torch::cat({dout, ctx}, -1))));
    return factored() ? torch::linear(drop(o), out_weight(), out_bias()) : out(drop(o));
  }
};
TORCH_MODULE_IMPL(lifted_net, lifted_net_impl);

std::string export_name(const std::string& torch_name) {
  auto replace_prefix = [&](const std::string& from, const std::string& to) -> std::string {
    return torch_name.rfind(from, 0) == 0 ? to + torch_name.substr(from.size()) : std::string{};
  };
  if (torch_name == "enc_embedding.weight") return "enc.embedding";
  if (torch_name == "dec_embedding.weight") return "dec.embedding";
  if (auto s = replace_prefix("enc_gru.", "enc.gru."); !s.empty()) return s;
  if (auto s = replace_prefix("dec_gru.", "dec.gru."); !s.empty()) return s;
  return torch_name;
}

model::weights export_weights(lifted_net& net, std::map<std::string, std::string> meta) {
  model::weights w;
  const auto& c = net->c;
  meta["architecture"] = "bigru-attn-gru";
  meta["vocab_in"] = std::to_string(c.vocab_in);
  meta["vocab_out"] = std::to_string(c.vocab_out);
  meta["emb"] = std::to_string(c.emb);
  meta["enc_hidden"] = std::to_string(c.enc_hidden);
  meta["enc_layers"] = std::to_string(c.enc_layers);
  meta["dec_hidden"] = std::to_string(c.dec_hidden);
  meta["dec_layers"] = std::to_string(c.dec_layers);
  w.meta = std::move(meta);
  torch::NoGradGuard ng;
  auto put = [&](const std::string& name, const torch::Tensor& value) {
    auto t = value.detach().to(torch::kFloat32).contiguous();
    model::tensor mt;
    for (auto d : t.sizes()) mt.shape.push_back(d);
    mt.data.assign(t.data_ptr<float>(), t.data_ptr<float>() + t.numel());
    w.tensors.emplace(name, std::move(mt));
  };
  for (const auto& p : net->named_parameters())
    if (p.key().rfind("factor_", 0) != 0) put(export_name(p.key()), p.value());
  if (net->factored()) {
    put("dec.embedding", net->dec_embedding());
    put("out.weight", net->out_weight());
    put("out.bias", net->out_bias());
  }
  return w;
}

struct encoded_example {
  std::vector<std::int64_t> src, tgt;  // tgt: <s> program </s>
};

struct batch_tensors {
  torch::Tensor src, src_len, tgt_in, tgt_out;
};

batch_tensors make_batch(const std::vector<encoded_example>& ex, std::span<const std::size_t> idx,
                         float word_dropout, std::int64_t first_word, std::mt19937_64& rng) {
  const auto B = static_cast<std::int64_t>(idx.size());
  std::int64_t Ts = 1, Tt = 1;
  for (auto i : idx) {
    Ts = std::max<std::int64_t>(Ts, static_cast<std::int64_t>(ex[i].src.size()));
    Tt = std::max<std::int64_t>(Tt, static_cast<std::int64_t>(ex[i].tgt.size()) - 1);
  }
  auto src = torch::zeros({B, Ts}, torch::kInt64);
  auto len = torch::zeros({B}, torch::kInt64);
  auto tin = torch::zeros({B, Tt}, torch::kInt64);
  auto tout = torch::zeros({B, Tt}, torch::kInt64);
  auto s = src.accessor<std::int64_t, 2>();
  auto l = len.accessor<std::int64_t, 1>();
  auto ti = tin.accessor<std::int64_t, 2>();
  auto to = tout.accessor<std::int64_t, 2>();
  std::uniform_real_distribution<float> u(0.f, 1.f);
  for (std::int64_t b = 0; b < B; ++b) {
    const auto& e = ex[idx[b]];
    for (std::size_t t = 0; t < e.src.size(); ++t) {
      auto id = e.src[t];
      if (word_dropout > 0 && id >= first_word && u(rng) < word_dropout) id = nlp::vocabulary::unk_id;
      s[b][static_cast<std::int64_t>(t)] = id;
    }
    l[b] = static_cast<std::int64_t>(e.src.size());
    for (std::size_t t = 0; t + 1 < e.tgt.size(); ++t) {
      ti[b][static_cast<std::int64_t>(t)] = e.tgt[t];
      to[b][static_cast<std::int64_t>(t)] = e.tgt[t + 1];
    }
  }
  return {src, len, tin, tout};
}

std::string format_duration(double s) {
  std::ostringstream o;
  int t = static_cast<int>(s + 0.5);
  if (t >= 3600) o << t / 3600 << "h";
  if (t >= 60) o << (t / 60) % 60 << "m";
  o << t % 60 << "s";
  return o.str();
}

std::string join_lines(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& t : v) s += t + "\n";
  return s;
}

/// `net` and a pattern classifier trained on the corpus's examples, as one file of two members.
model::weights with_pattern_classifier(model::weights net, const corpus& corp, std::ostream& log) {
  std::vector<nlp::pattern_example> examples;
  examples.reserve(corp.examples.size());
  for (const auto& e : corp.examples) examples.push_back({e.source, e.program});
  const auto cls = nlp::train_pattern_classifier(examples, nlp::pattern_classifier_options{});
  log << "pattern classifier: " << cls.classes().size() << " classes, trained on " << examples.size()
      << " examples\n";
  std::vector<model::weights> members;
  members.push_back(std::move(net));
  members.push_back(cls.to_weights());
  return model::make_ensemble(std::move(members));
}

// Network member k of the model file at `path` (pattern classifiers and channel networks are
// not counted), for fine-tuning; only the plain output layer's networks.
model::weights initial_network(const std::string& path, int k) {
  int n = 0;
  for (auto& m : model::ensemble_members(model::load_weights(path))) {
    if (m.meta.count("model") == 0 || m.meta.at("model") != "lifted_translator") continue;
    if (n++ != k) continue;
    if (m.meta.count("factored_output") != 0)
      throw error(error::kind::input, "init: " + path + " member " + std::to_string(k) +
                                          " has a factored output layer; only plain networks are fine-tuned");
    return std::move(m);
  }
  throw error(error::kind::input, "init: " + path + " has " + std::to_string(n) +
                                      " lifted-translator network(s), no member " + std::to_string(k));
}

// Copies `w` (initial_network) into `net`, whose vocabulary `vocab` begins with `words`' and
// whose program tokens begin with the file's. A word the file does not know starts as the
// network read it: the row of the word its unknown-word map sends it to, else <unk>'s. A
// program token the file does not know keeps its initialized rows.
void start_from(lifted_net& net, const model::weights& w, const nlp::word_table& words,
                const nlp::vocabulary& vocab, std::ostream& log) {
  torch::NoGradGuard ng;
  int mapped = 0;
  for (auto& p : net->named_parameters()) {
    const auto name = export_name(p.key());
    const auto it = w.tensors.find(name);
    if (it == w.tensors.end()) throw error(error::kind::model, "init: the file has no tensor " + name);
    const auto& t = it->second;
    auto src = torch::from_blob(const_cast<float*>(t.data.data()), t.shape, torch::kFloat32);
    auto dst = p.value();
    const bool by_rows = name == "enc.embedding" || name == "dec.embedding" || name == "out.weight" ||
                         name == "out.bias";
    const bool fits = src.dim() == dst.dim() && (by_rows ? src.size(0) <= dst.size(0) : src.size(0) == dst.size(0)) &&
                      src.sizes().slice(1) == dst.sizes().slice(1);
    if (!fits) throw error(error::kind::model, "init: tensor " + name + " has another shape than this network's");
    dst.slice(0, 0, src.size(0)).copy_(src);
    if (name != "enc.embedding") continue;
    for (auto id = static_cast<std::int32_t>(words.vocab.size()); id < static_cast<std::int32_t>(vocab.size()); ++id)
      if (const auto o = words.oov.find(vocab.token(id)); o != words.oov.end()) {
        dst[id].copy_(src[o->second]);
        ++mapped;
      } else {
        dst[id].copy_(src[nlp::vocabulary::unk_id]);
      }
  }
  log << "init: started from a network of " << words.vocab.size() << " words; new to it: "
      << vocab.size() - words.vocab.size() << " (" << mapped
      << " starting as their unknown-word-map neighbour, the rest as <unk>)\n";
}

}  // namespace

int train_lifted(const train_options& o, std::ostream& log) {
  if (o.channel && (o.factored_output != train_options::factoring::none || o.open_untargeted))
    throw error(error::kind::input, "channel: the factored output and open macros are the forward network's");
  if (o.open_bias != 0.0f && !o.open_untargeted)
    throw error(error::kind::input, "open bias: needs the untargeted tokens left out of the loss (open_untargeted)");
  if (o.channel && o.pattern_classifier)
    throw error(error::kind::input, "channel: the pattern classifier goes with the forward network");
  torch::manual_seed(static_cast<std::uint64_t>(o.seed));
  torch::set_num_threads(std::max(1, o.threads));
  corpus_options co;
  co.split = o.split;
  co.extra_csv = o.extra_csv;
  co.style = o.style;
  co.seed = o.seed;
  co.compositions = o.compositions;
  co.short_parts = o.short_parts;
  co.shared_places = o.shared_places;
  co.either = o.either;
  co.clause_lists = o.clause_lists;
  co.period_lists = o.period_lists;
  co.postposed_clauses = o.postposed_clauses;
  co.human_repeat = o.human_repeat;
  co.synthetic = o.synthetic;
  co.synthetic_composition_rate = o.synthetic_composition_rate;
  co.synthetic_reused_places = o.synthetic_reused_places;
  co.synthetic_choice_parts = o.synthetic_choice_parts;
  co.synthetic_counted_steps = o.synthetic_counted_steps;
  co.synthetic_stays = o.synthetic_stays;
  co.synthetic_revisits = o.synthetic_revisits;
  co.synthetic_afterthoughts = o.synthetic_afterthoughts;
  co.min_type_examples = o.min_type_examples;
  co.validation = o.validation;
  co.validation_types = o.validation_types;
  auto corp = build_corpus(o.data_dir, co);
  if (o.reversed_lists)
    for (auto& e : corp.examples) e.program = nlp::mark_reversed_lists(e.program);
  // fine-tuning: the starting network's words first, in its order, then the corpus's new ones
  std::optional<model::weights> start;
  std::optional<nlp::word_table> start_words;
  if (!o.init.empty()) {
    if (o.channel) throw error(error::kind::input, "init: the channel network is not fine-tuned");
    if (std::error_code ec; fs::equivalent(o.init, o.out, ec))
      throw error(error::kind::input, "init: the output " + o.out + " is the file it starts from; write elsewhere");
    start = initial_network(o.init, o.init_member);
    // a network keeps what it saw: a split's model starts only from that split's networks, so
    // that no held-out row reaches it through the starting weights
    const auto it = start->meta.find("split");
    const std::string theirs = it == start->meta.end() ? "?" : it->second;
    if (theirs != (o.split.empty() ? "all" : o.split))
      throw error(error::kind::input, "init: " + o.init + " member " + std::to_string(o.init_member) +
                                          " was trained on " + (theirs == "all" ? "all human data" : "split " + theirs) +
                                          ", not on " + (o.split.empty() ? "all human data" : "split " + o.split));
    start_words = nlp::word_table::read(*start, "source_vocab", start->meta_int("vocab_in"));
  }
  auto vocab = start_words ? start_words->vocab : nlp::vocabulary{};
  const auto corpus_words = build_vocabulary(corp);
  for (const auto& t : corpus_words.tokens()) vocab.add(t);
  const auto first_word = static_cast<std::int64_t>(2 + nlp::max_slots + nlp::max_counts);
  // the channel network's command side: the words' ids, then <s> and </s> (nlp/channel.hh)
  const auto command_bos = static_cast<std::int64_t>(vocab.size());
  const auto command_eos = command_bos + 1;
  std::vector<encoded_example> ex;
  ex.reserve(corp.examples.size());
  for (const auto& e : corp.examples) {
    encoded_example x;
    std::vector<std::int64_t> words, program;
    for (const auto& t : e.source) words.push_back(vocab.id(t));
    if (words.empty()) words.push_back(nlp::vocabulary::unk_id);
    for (const auto& t : e.program) program.push_back(nlp::program_token_id(t));
    if (o.channel) {
      x.src = std::move(program);
      x.tgt.push_back(command_bos);
      x.tgt.insert(x.tgt.end(), words.begin(), words.end());
      x.tgt.push_back(command_eos);
    } else {
      x.src = std::move(words);
      x.tgt.push_back(nlp::program_bos);
      x.tgt.insert(x.tgt.end(), program.begin(), program.end());
      x.tgt.push_back(nlp::program_eos);
    }
    ex.push_back(std::move(x));
  }
  log << "lifted corpus" << (o.split.empty() ? std::string(" (all human data)") : " (split " + o.split + ")")
      << ": " << corp.human_rows << " human rows (" << corp.skipped_rows << " skipped"
      << (corp.extra_rows > 0 ? ", " + std::to_string(corp.extra_rows) + " read from extra files" : std::string())
      << "), "
      << corp.synthetic << " synthetic (" << corp.grammar_synthetic << " from the grammar, "
      << corp.dropped_leaks << " dropped as held-out instances), ";
  if (o.postposed_clauses) log << corp.postposed << " rows with their opening clause last, ";
  log << corp.validation.size() << " validation, " << ex.size() << " examples per epoch, vocabulary "
      << vocab.size() << "\n";

  const auto n_program = static_cast<int>(nlp::program_tokens().size());
  const auto n_words = static_cast<int>(vocab.size());
  // the shape: the starting network's when fine-tuning
  const auto shape = [&](const char* key, int fresh) { return start ? start->meta_int(key) : fresh; };
  net_config cfg{o.channel ? n_program : n_words, o.channel ? n_words + 2 : n_program,
                 shape("emb", o.emb), shape("enc_hidden", o.enc_hidden), shape("enc_layers", o.enc_layers),
                 shape("dec_hidden", o.dec_hidden), shape("dec_layers", o.dec_layers), o.dropout};
  if (start && o.factored_output != train_options::factoring::none)
    throw error(error::kind::input, "init: fine-tuning keeps the plain output layer (no factored output)");
  if (o.factored_output != train_options::factoring::none) {
    cfg.factors = factor_matrix(o.factored_output == train_options::factoring::average,
                                o.operator_factors);
    cfg.factors_summed = o.factored_output == train_options::factoring::sum;
  }
  lifted_net net(cfg);
  if (start) start_from(net, *start, *start_words, vocab, log);
  // With o.open_untargeted, the tokens no target uses (a held-out type's macro) leave the
  // training softmax: the loss does not teach that they never come, and their factored scores
  // are learned only through the factors they share.
  torch::Tensor untargeted;
  std::vector<std::string> open_macros;  // the macros no target uses, for o.open_bias
  if (o.open_untargeted) {
    std::vector<bool> used(nlp::program_tokens().size(), false);
    for (const auto& e : ex)
      for (auto t : e.tgt) used[static_cast<std::size_t>(t)] = true;
    untargeted = torch::zeros({static_cast<std::int64_t>(used.size())});
    int n = 0;
    for (std::size_t t = 0; t < used.size(); ++t)
      if (!used[t]) untargeted[static_cast<std::int64_t>(t)] = -1e4, ++n;
    log << n << " program tokens no training target uses left out of the loss\n";
    for (auto name : nlp::pattern_names())
      if (!used[static_cast<std::size_t>(nlp::program_token_id(name))]) open_macros.emplace_back(name);
  }
  // The weights as shipped: exported, with the open macros' bias shifted by o.open_bias.
  auto exported = [&](std::map<std::string, std::string> meta) {
    auto w = export_weights(net, std::move(meta));
    if (o.open_bias != 0.0f) add_open_bias(w, o.open_bias, open_macros);
    return w;
  };
  torch::optim::Adam opt(net->parameters(), torch::optim::AdamOptions(o.lr));

  std::string oov_text;
  if (!o.vectors.empty() && fs::exists(o.vectors)) {
    auto vecs = nlp::load_embeddings(o.vectors);
    auto map = build_oov_map(vocab, vecs, {static_cast<std::size_t>(o.oov_words), o.oov_min_cosine});
    oov_text = format_oov_map(map);
    log << "oov map: " << map.size() << " unknown words mapped to known ones (" << o.vectors << ")\n";
  }
  auto make_meta = [&](double total_s) {
  std::map<std::string, std::string> meta;
  meta["model"] = o.channel ? "lifted_channel" : "lifted_translator";
  meta["split"] = o.split.empty() ? "all" : o.split;
  meta["seed"] = std::to_string(o.seed);
  meta["epochs"] = std::to_string(o.epochs);
  if (!o.extra_csv.empty()) meta["extra_rows"] = std::to_string(corp.extra_rows);
  if (start) {
    meta["init"] = o.init + " member " + std::to_string(o.init_member);
    if (const auto it = start->meta.find("seed"); it != start->meta.end()) meta["init_seed"] = it->second;
  }
  meta["target_style"] = o.style == nlp::target_style::macro ? "macro" : "raw";
  if (o.factored_output != train_options::factoring::none) {
    meta["factored_output"] = o.factored_output == train_options::factoring::average ? "average" : "sum";
    if (o.operator_factors) meta["operator_factors"] = "1";
  }
  if (o.open_untargeted) meta["open_untargeted"] = "1";
  meta["examples_per_epoch"] = std::to_string(ex.size());
  meta["human_rows"] = std::to_string(corp.human_rows);
  meta["compositions"] = std::to_string(o.compositions);
  if (o.short_parts > 0) meta["short_parts"] = std::to_string(o.short_parts);
  if (o.shared_places > 0) meta["shared_places"] = std::to_string(o.shared_places);
  if (o.either > 0) meta["either"] = std::to_string(o.either);
  if (o.clause_lists) meta["clause_lists"] = "1";
  if (o.period_lists) meta["period_lists"] = "1";
  if (o.postposed_clauses) meta["postposed_clauses"] = "1";
  if (o.reversed_lists) meta["reversed_lists"] = "1";
  meta["human_repeat"] = std::to_string(o.human_repeat);
  meta["train_seconds"] = std::to_string(static_cast<int>(total_s));
  meta[o.channel ? "command_vocab" : "source_vocab"] = join_lines(vocab.tokens());
  std::vector<std::string> out_tokens(nlp::program_tokens().begin(), nlp::program_tokens().end());
  meta["program_vocab"] = join_lines(out_tokens);
  if (!oov_text.empty()) {
    meta["oov_map"] = oov_text;
    meta["oov_map_options"] = std::to_string(o.oov_words) + " " + std::to_string(o.oov_min_cosine);
  }
  meta["synthetic"] = std::to_string(o.synthetic);
  if (o.synthetic_reused_places != train_options{}.synthetic_reused_places)
    meta["synthetic_reused_places"] = std::to_string(o.synthetic_reused_places);
  if (o.synthetic_choice_parts > 0)
    meta["synthetic_choice_parts"] = std::to_string(o.synthetic_choice_parts);
  if (o.synthetic_counted_steps > 0)
    meta["synthetic_counted_steps"] = std::to_string(o.synthetic_counted_steps);
  if (o.synthetic_stays > 0) meta["synthetic_stays"] = std::to_string(o.synthetic_stays);
  if (o.synthetic_revisits > 0)
    meta["synthetic_revisits"] = std::to_string(o.synthetic_revisits);
  if (o.synthetic_afterthoughts > 0)
    meta["synthetic_afterthoughts"] = std::to_string(o.synthetic_afterthoughts);
  meta["min_type_examples"] = std::to_string(o.min_type_examples);
  meta["validation"] = std::to_string(corp.validation.size());
  return meta;
  };
  // validation accuracy (equivalence) of the current network through the lean inference path
  automata::language_checker checker;
  auto validate = [&]() -> double {
    if (corp.validation.empty()) return -1;
    net->eval();
    auto w = std::make_shared<const model::weights>(exported(make_meta(0)));
    nlp::lifted_translator tr(w);
    int ok = 0;
    for (const auto& r : corp.validation) {
      auto got = tr.translate(r.utterance).ltl;
      bool good = got == r.ltl;
      if (!good) {
        auto f = ltl::parse_lbt(got), g = ltl::parse_lbt(r.ltl);
        good = f.ok() && g.ok() && checker.are_equivalent(f.value, g.value);
      }
      ok += good;
    }
    net->train();
    return 100.0 * ok / static_cast<double>(corp.validation.size());
  };
  fs::create_directories(o.work_dir);
  if (!corp.validation.empty()) {  // for `l2l-train evalfile`
    std::ofstream v(o.work_dir + "/validation.tsv");
    for (const auto& r : corp.validation)
      v << r.pattern_type << "\t" << data::num_props(r) << "\t" << r.utterance << "\t" << r.ltl << "\n";
  }
  {  // what the network is trained on, one example per line, for audits
    std::ofstream cf(o.work_dir + "/corpus.tsv");
    auto joined = [](const std::vector<std::string>& v) {
      std::string s;
      for (const auto& t : v) {
        if (!s.empty()) s += ' ';
        s += t;
      }
      return s;
    };
    for (const auto& e : corp.examples)
      cf << e.pattern << "\t" << e.n << "\t" << joined(e.source) << "\t" << joined(e.program) << "\n";
  }
  const std::string ckpt = o.work_dir + "/checkpoint.pt";
  const std::string ckpt_meta = o.work_dir + "/checkpoint.txt";
  std::mt19937_64 rng(o.seed);
  int start_epoch = 0;
  if (o.resume && fs::exists(ckpt) && fs::exists(ckpt_meta)) {
    torch::serialize::InputArchive ar;
    ar.load_from(ckpt);
    torch::serialize::InputArchive mar, oar;
    ar.read("model", mar);
    ar.read("optimizer", oar);
    net->load(mar);
    opt.load(oar);
    std::ifstream m(ckpt_meta);
    std::size_t vsize = 0;
    m >> start_epoch >> vsize >> rng;
    if (!m || vsize != vocab.size())
      throw error(error::kind::model, "checkpoint " + ckpt_meta + " does not match this corpus");
    log << "resuming after epoch " << start_epoch << "\n";
  }

  // length buckets: sort by source length (random tie-break), cut into batches
  auto t_start = std::chrono::steady_clock::now();
  std::size_t seen_total = 0;
  const std::size_t n_batches_epoch = (ex.size() + o.batch - 1) / o.batch;
  const std::size_t total_batches = n_batches_epoch * static_cast<std::size_t>(o.epochs - start_epoch);
  std::size_t batches_done = 0;
  for (int epoch = start_epoch; epoch < o.epochs; ++epoch) {
    net->train();
    // learning rate: constant, then halved for each of the last three epochs
    const int decays = std::max(0, epoch - (o.epochs - 3) + 1);
    const float lr = o.lr * std::pow(0.5f, static_cast<float>(decays));
    for (auto& g : opt.param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(lr);

    std::vector<std::size_t> order(ex.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    std::stable_sort(order.begin(), order.end(),
                     [&](auto a, auto b) { return ex[a].src.size() < ex[b].src.size(); });
    std::vector<std::pair<std::size_t, std::size_t>> batches;
    for (std::size_t i = 0; i < order.size(); i += o.batch)
      batches.emplace_back(i, std::min(order.size(), i + o.batch));
    std::shuffle(batches.begin(), batches.end(), rng);
    double loss_sum = 0;
    std::size_t loss_n = 0;
    auto t_epoch = std::chrono::steady_clock::now();
    for (std::size_t bi = 0; bi < batches.size(); ++bi) {
      auto [b0, b1] = batches[bi];
      // word dropout hides source words; the channel network's source is a program
      auto bt = make_batch(ex, std::span(order).subspan(b0, b1 - b0), o.channel ? 0.0f : o.word_dropout,
                           first_word, rng);
      opt.zero_grad();
      auto logits = net->forward(bt.src, bt.src_len, bt.tgt_in);
      if (untargeted.defined()) logits = logits + untargeted;
      auto loss = torch::nn::functional::cross_entropy(
          logits.reshape({-1, cfg.vocab_out}), bt.tgt_out.reshape({-1}),
          torch::nn::functional::CrossEntropyFuncOptions().ignore_index(0).label_smoothing(
              o.label_smoothing));
      loss.backward();
      torch::nn::utils::clip_grad_norm_(net->parameters(), 1.0);
      opt.step();
      loss_sum += loss.item<double>();
      ++loss_n;
      seen_total += b1 - b0;
      ++batches_done;
      if (o.progress && (bi % 5 == 0 || bi + 1 == batches.size())) {
        double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
        double eps = seen_total / std::max(el, 1e-9);
        double eta = el / batches_done * (total_batches - batches_done);
        int filled = static_cast<int>(30.0 * (bi + 1) / batches.size());
        log << "\repoch " << epoch + 1 << "/" << o.epochs << " [" << std::string(filled, '#')
            << std::string(30 - filled, '.') << "] loss " << std::fixed << std::setprecision(4)
            << loss_sum / loss_n << "  " << std::setprecision(0) << eps << " ex/s  ETA "
            << format_duration(eta) << "   " << std::flush;
      }
    }
    double ep_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_epoch).count();
    log << "\nepoch " << epoch + 1 << " done: loss " << std::setprecision(4) << loss_sum / loss_n
        << ", " << format_duration(ep_s);
    if (!corp.validation.empty() && !o.channel)
      log << ", validation " << std::setprecision(2) << validate() << " % of "
          << corp.validation.size();
    log << "\n";
    // checkpoint (atomic replace)
    {
      torch::serialize::OutputArchive ar, mar, oar;
      net->save(mar);
      opt.save(oar);
      ar.write("model", mar);
      ar.write("optimizer", oar);
      ar.save_to(ckpt + ".tmp");
      std::ofstream m(ckpt_meta + ".tmp");
      m << epoch + 1 << " " << vocab.size() << "\n" << rng << "\n";
      m.close();
      fs::rename(ckpt + ".tmp", ckpt);
      fs::rename(ckpt_meta + ".tmp", ckpt_meta);
    }
  }
  double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  net->eval();
  auto meta = make_meta(total_s);
  auto w = exported(meta);
  if (o.pattern_classifier) w = with_pattern_classifier(std::move(w), corp, log);
  if (auto parent = fs::path(o.out).parent_path(); !parent.empty()) fs::create_directories(parent);
  model::save_weights(w, o.out);
  log << "wrote " << o.out << " (" << w.num_parameters() << " parameters) after "
      << format_duration(total_s) << " of training\n";
  return 0;
}

void write_tiny_fixture(const std::string& dir, std::uint64_t seed) {
  torch::manual_seed(seed);
  net_config cfg{20, static_cast<int>(nlp::program_tokens().size()), 8, 6, 2, 10, 2, 0.0f};
  lifted_net net(cfg);
  net->eval();
  torch::NoGradGuard ng;
  // make biases non-trivial so the parity test sees them
  for (auto& p : net->named_parameters())
    if (p.key().find("bias") != std::string::npos) p.value().uniform_(-0.5, 0.5);
  std::mt19937_64 rng(seed);
  std::vector<std::vector<std::int64_t>> sources{{2, 5, 7, 19, 3}, {4}, {9, 8, 7, 6, 5, 4, 3, 2, 11}};
  std::vector<std::int64_t> tgt{nlp::program_bos, 5, 9, 20, 33, 40};
  fs::create_directories(dir);
  std::ofstream out(dir + "/logits.txt");
  out << "# libtorch logits of tiny.l2lw for teacher-forced targets (training/trainer.cc)\n";
  out << std::setprecision(9);
  // batched forward, padded: checks masking and packing against the one-by-one results
  const auto B = static_cast<std::int64_t>(sources.size());
  std::int64_t Ts = 0;
  for (auto& s : sources) Ts = std::max<std::int64_t>(Ts, static_cast<std::int64_t>(s.size()));
  auto src = torch::zeros({B, Ts}, torch::kInt64);
  auto len = torch::zeros({B}, torch::kInt64);
  for (std::int64_t b = 0; b < B; ++b) {
    for (std::size_t t = 0; t < sources[b].size(); ++t) src[b][static_cast<long>(t)] = sources[b][t];
    len[b] = static_cast<std::int64_t>(sources[b].size());
  }
  auto tin = torch::tensor(tgt, torch::kInt64).unsqueeze(0).repeat({B, 1});
  auto batched = net->forward(src, len, tin);
  for (std::int64_t b = 0; b < B; ++b) {
    auto s1 = torch::tensor(sources[b], torch::kInt64).unsqueeze(0);
    auto l1 = torch::tensor(std::vector<std::int64_t>{static_cast<std::int64_t>(sources[b].size())},
                            torch::kInt64);
    auto single = net->forward(s1, l1, tin.slice(0, 0, 1))[0];
    if (!torch::allclose(single, batched[b], 1e-4, 1e-5))
      throw error(error::kind::internal, "tiny fixture: batched and single logits differ");
    out << "case\nsrc";
    for (auto id : sources[b]) out << " " << id;
    out << "\ntgt";
    for (auto id : tgt) out << " " << id;
    out << "\n";
    for (std::int64_t t = 0; t < single.size(0); ++t) {
      out << "logits";
      auto row = single[t].contiguous();
      for (std::int64_t v = 0; v < row.size(0); ++v) out << " " << row[v].item<float>();
      out << "\n";
    }
  }
  std::map<std::string, std::string> meta{{"model", "tiny_parity_fixture"}, {"seed", std::to_string(seed)}};
  model::save_weights(export_weights(net, meta), dir + "/tiny.l2lw");
}

}  // namespace lang2ltl::training
