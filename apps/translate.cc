// SPDX-License-Identifier: MIT
// `lang2ltl translate`: for now the lifted path only. `translate --lifted "go to a then b"`
// prints the lifted formula in LBT; `--batch FILE` translates one command per line, in order,
// on several threads. The grounded path (map, RER, REG) will be added beside `run_lifted`.
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hh"
#include "lang2ltl/nlp/lifted_translator.hh"

namespace lang2ltl::apps {

namespace {

struct translate_args {
  bool lifted = false;
  std::string model, split, batch, command;
  unsigned threads = 0;
  int beam = 1;
  bool json = false;
};

std::string lifted_model_path(const translate_args& a) {
  if (!a.model.empty() && !a.split.empty()) throw usage_error("translate: give --model or --split, not both");
  if (!a.model.empty()) return a.model;
  const std::string name = a.split.empty() ? "default" : a.split;
  auto path = project_home() + "/models/lifted_" + name + ".l2lw";
  if (!std::filesystem::exists(path))
    throw usage_error("translate: no shipped model for " +
                      (a.split.empty() ? std::string("the default") : "split " + a.split) + " (" +
                      path + ")");
  return path;
}

int run_lifted(const translate_args& a) {
  auto tr = nlp::load_lifted_translator(lifted_model_path(a));
  nlp::decode_options opt{.beam = a.beam};
  auto print = [&](const std::string& cmd, const nlp::lifted_translation& t) {
    if (a.json) {
      nlohmann::json j{{"command", cmd}, {"lifted", {{"command", cmd}, {"ltl", t.ltl}}},
                       {"program", t.program}, {"log_prob", t.log_prob}};
      std::cout << j.dump() << "\n";
    } else {
      std::cout << t.ltl << "\n";
    }
  };
  if (!a.batch.empty()) {
    std::istringstream in(read_file_or_stdin(a.batch));
    std::vector<std::string> cmds;
    for (std::string l; std::getline(in, l);) {
      if (!l.empty() && l.back() == '\r') l.pop_back();
      cmds.push_back(l);
    }
    auto out = tr.translate_batch(cmds, a.threads, opt);
    for (std::size_t i = 0; i < cmds.size(); ++i) print(cmds[i], out[i]);
    return exit_ok;
  }
  if (a.command.empty()) throw usage_error("translate: give a COMMAND or --batch FILE");
  print(a.command, tr.translate(a.command, opt));
  return exit_ok;
}

}  // namespace

command add_translate(CLI::App& root) {
  command c;
  auto a = std::make_shared<translate_args>();
  c.app = root.add_subcommand("translate", "Translate a navigation command to LTL");
  c.app->add_flag("--lifted", a->lifted,
                  "the command is lifted (places are the letters a b c d h j k l n o p q r s y z): "
                  "print the lifted formula in LBT");
  c.app->add_option("--model", a->model, "lifted model file (default models/lifted_default.l2lw)");
  c.app->add_option("--split", a->split,
                    "use the shipped model trained on this split's training set (utt_0.2_SEED, ...)");
  c.app->add_option("--batch", a->batch, "one command per line (- for stdin); one formula per line");
  c.app->add_option("--threads", a->threads, "threads for --batch (0: all cores)");
  c.app->add_option("--beam", a->beam, "beam size (1: greedy)")->check(CLI::Range(1, 64));
  c.app->add_flag("--json", a->json, "one JSON object per command");
  c.app->add_option("command", a->command, "the command");
  c.run = [a]() -> int {
    if (!a->lifted) throw usage_error("translate: only --lifted is implemented yet");
    return run_lifted(*a);
  };
  return c;
}

}  // namespace lang2ltl::apps
