// SPDX-License-Identifier: MIT
#include "common/cli.hh"

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "lang2ltl/core/error.hh"

namespace lang2ltl::apps {

int protected_run(const std::function<int()>& body) {
  try {
    return body();
  } catch (const usage_error& e) {
    std::cerr << "lang2ltl: " << e.what() << "\n";
  } catch (const lang2ltl::error& e) {
    std::cerr << "lang2ltl: " << e.what() << "\n";
  } catch (const std::bad_alloc&) {
    std::cerr << "lang2ltl: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "lang2ltl: " << e.what() << "\n";
  }
  return exit_error;
}

std::string read_file_or_stdin(const std::string& path) {
  if (path == "-") {
    std::ostringstream ss;
    ss << std::cin.rdbuf();
    return ss.str();
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw usage_error(path + ": cannot open file");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw usage_error(path + ": read error");
  return text;
}

std::string project_home() {
  if (const char* env = std::getenv("LANG2LTL_HOME"); env && *env) return env;
  return L2L_SOURCE_DIR;
}

void add_reading_options(CLI::App* app, nlp::decode_options& decode, bool with_beam) {
  if (with_beam)
    app->add_option("--beam", decode.beam, "beam size of the lifted translator (1: greedy)")
        ->capture_default_str()
        ->check(CLI::Range(1, 64));
  app->add_option("--clause-margin", decode.clause_margin,
                  "also read a command of several clauses clause by clause, and take that "
                  "reading when the sentence model gives it at most this many nats less than "
                  "its best; parts joined by \"in addition\", \"moreover\", ... are always "
                  "conjoined (a warning says so; 0: read every command whole)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  app->add_option_function<std::string>(
         "--likeliest",
         [&decode](const std::string& v) { decode.likeliest_language = v == "language"; },
         "which reading of the lifted translator's beam to take: the likeliest meaning, its "
         "programs' probabilities summed (language, the default), or the likeliest single "
         "program (program)")
      ->check(CLI::IsMember({"program", "language"}))
      ->default_str(decode.likeliest_language ? "language" : "program");
  app->add_option("--channel-weight", decode.channel_weight,
                  "with a channel network in the model file, rank the beam's readings by their "
                  "log-probability plus this times the channel's log P(command | reading) "
                  "(0: the search's own order)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  app->add_option_function<std::string>(
         "--pattern-backoff",
         [&decode](const std::string& v) { decode.pattern_backoff = v == "on"; },
         "with a pattern classifier in the model file, rescore the beam's readings by its "
         "probability of their patterns when one of them has a number of places the networks "
         "never trained on (on, the default), or never (off)")
      ->check(CLI::IsMember({"on", "off"}))
      ->default_str(decode.pattern_backoff ? "on" : "off");
}

}  // namespace lang2ltl::apps
