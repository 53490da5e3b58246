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

void add_likeliest_option(CLI::App* app, bool& likeliest_language) {
  app->add_option_function<std::string>(
         "--likeliest",
         [&likeliest_language](const std::string& v) { likeliest_language = v == "language"; },
         "which reading of the lifted translator's beam to take: the likeliest meaning, its "
         "programs' probabilities summed (language, the default), or the likeliest single "
         "program (program)")
      ->check(CLI::IsMember({"program", "language"}))
      ->default_str(likeliest_language ? "language" : "program");
}

}  // namespace lang2ltl::apps
