// SPDX-License-Identifier: MIT
// `lang2ltl serve [--port P] [--host H] [--map M ...]`: the pipeline over HTTP. A JSON API
// (GET /api/health, GET /api/maps, POST /api/translate, POST /api/plan) and, at GET /, one
// self-contained page (apps/serve/index.html, embedded at build time) that draws the plan on the
// map. Models load once; maps given with --map are prepared once; the pipeline is shared by
// httplib's worker threads (its translate is const). Bad requests get 4xx {"error", "kind"}
// (docs/serve.md) and the server keeps serving; SIGINT and SIGTERM stop it cleanly.
#include <httplib.h>
#include <signal.h>
#include <sys/socket.h>

#include <atomic>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "commands.hh"
#include "common/pipeline_setup.hh"
#include "lang2ltl/core/error.hh"
#include "lang2ltl/ltl/parse.hh"
#include "lang2ltl/maps/parse.hh"
#include "lang2ltl/pipeline/json.hh"
#include "lang2ltl/planning/plan.hh"
#include "serve_page.hh"  // generated from apps/serve/index.html

namespace lang2ltl::apps {
namespace {

using nlohmann::json;

/// Request bodies larger than this are refused with 413 before they are read.
constexpr std::size_t max_body_bytes = std::size_t{2} << 20;
/// Commands longer than this (bytes) are refused with 413: no navigation command is that long.
constexpr std::size_t max_command_bytes = 2000;
/// Inline maps (a map object in the request) kept prepared, most recently used first.
constexpr std::size_t inline_map_cache_size = 8;

struct serve_args {
  std::string host = "127.0.0.1";
  int port = 8080;
  std::vector<std::string> maps;
  unsigned threads = 0;
  nlp::decode_options decode;
  bool quiet = false;
  model_choice models;
};

/// A request that cannot be answered, with the HTTP status and error kind it maps to.
struct http_error : std::runtime_error {
  http_error(int status, std::string kind, const std::string& message)
      : std::runtime_error(message), status(status), kind(std::move(kind)) {}

  int status;
  std::string kind;
};

/// 400: the request itself is malformed (JSON syntax, missing or mistyped fields).
[[noreturn]] void report_bad_request(const std::string& message) {
  throw http_error(400, "input", message);
}

/// 422: well-formed, but its content cannot be used (a map or formula with errors).
[[noreturn]] void report_unprocessable(const std::string& message) {
  throw http_error(422, "input", message);
}

const char* kind_name(error::kind k) {
  switch (k) {
    case error::kind::input:
      return "input";
    case error::kind::model:
      return "model";
    case error::kind::io:
      return "io";
    case error::kind::limit:
      return "limit";
    case error::kind::internal:
      return "internal";
  }
  return "internal";
}

/// The one place where outcomes become HTTP statuses (house style §2.4): unusable input 422,
/// a work limit 503, everything else 500.
int http_status(error::kind k) {
  switch (k) {
    case error::kind::input:
      return 422;
    case error::kind::limit:
      return 503;
    default:
      return 500;
  }
}

void send_json(httplib::Response& res, int status, const std::string& body) {
  res.status = status;
  res.set_content(body, "application/json");
}

/// `text` with every invalid UTF-8 sequence replaced by U+FFFD (messages may quote input).
std::string valid_utf8(const std::string& text) {
  return json::parse(json(text).dump(-1, ' ', false, json::error_handler_t::replace))
      .get<std::string>();
}

void send_error(httplib::Response& res, int status, const std::string& message,
                const std::string& kind) {
  send_json(res, status, pipeline::error_json(valid_utf8(message), kind));
}

/// The request body as a JSON object whose members are all in `allowed`.
json parse_body(const httplib::Request& req, const std::set<std::string>& allowed) {
  json j;
  try {
    j = json::parse(req.body);
  } catch (const json::parse_error& e) {
    // "[json.exception.parse_error.101] parse error at line 1, column 2: ..." -> from "line".
    std::string what = e.what();
    if (auto at = what.find("] "); at != std::string::npos)
      what.erase(0, at + 2);
    report_bad_request("the request body is not valid JSON: " + what);
  }
  if (!j.is_object())
    report_bad_request("the request body must be a JSON object");
  for (const auto& [key, value] : j.items()) {
    if (!allowed.contains(key))
      report_bad_request("unknown field \"" + key + "\"");
  }
  return j;
}

/// The string member `field` of `j`, when present; throws 400 when it is not a string.
std::optional<std::string> string_field(const json& j, const std::string& field) {
  auto it = j.find(field);
  if (it == j.end() || it->is_null())
    return std::nullopt;
  if (!it->is_string())
    report_bad_request("field \"" + field + "\" must be a string");
  return it->get<std::string>();
}

/// Checks the command's size: empty is 400, over max_command_bytes is 413.
const std::string& checked_command(const std::string& command) {
  if (command.find_first_not_of(" \t\r\n") == std::string::npos)
    report_bad_request("field \"command\" is empty");
  if (command.size() > max_command_bytes) {
    throw http_error(413, "limit",
                     "field \"command\" is " + std::to_string(command.size())
                         + " bytes; the limit is " + std::to_string(max_command_bytes));
  }
  return command;
}

/// A map for drawing: landmarks and the graph with node coordinates and edges.
json map_listing(const maps::semantic_map& m) {
  json landmarks = json::array();
  for (const auto& l : m.landmarks()) {
    json attrs = json::object();
    for (const auto& [k, v] : l.attributes) attrs[k] = v;
    landmarks.push_back({{"key", l.key}, {"proposition", l.proposition}, {"attributes", attrs}});
  }
  json j{{"name", m.name()}, {"landmarks", landmarks}, {"graph", nullptr}};
  if (!m.has_graph())
    return j;
  const auto& g = m.graph();
  json nodes = json::array(), edges = json::array();
  for (std::uint32_t v = 0; v < g.num_nodes(); ++v) {
    const auto& n = g.at(v);
    json keys = json::array();
    for (auto l : n.landmarks) keys.push_back(m.landmarks()[l].key);
    nodes.push_back({{"id", n.id},
                     {"xy", n.xy ? json::array({(*n.xy)[0], (*n.xy)[1]}) : json(nullptr)},
                     {"landmarks", keys}});
  }
  // Arcs in both directions are one undirected edge; a lone arc is a directed edge.
  auto has_arc = [&](std::uint32_t from, std::uint32_t to) {
    for (auto w : g.successors(from))
      if (w == to)
        return true;
    return false;
  };
  for (std::uint32_t v = 0; v < g.num_nodes(); ++v) {
    for (auto w : g.successors(v)) {
      const bool back = has_arc(w, v);
      if (back && w < v)
        continue;
      edges.push_back({{"from", g.at(v).id}, {"to", g.at(w).id}, {"directed", !back}});
    }
  }
  j["graph"] = {{"start", g.at(g.start()).id}, {"nodes", nodes}, {"edges", edges}};
  return j;
}

/// The maps the server knows: those given with --map (prepared at start, by name) and a few
/// recently used inline maps.
class map_store {
 public:
  map_store(const pipeline::components& parts, const std::vector<std::string>& paths)
      : parts_(parts) {
    json listing = json::array();
    for (const auto& path : paths) {
      auto m = read_semantic_map(path);
      if (m.name().empty())
        m.set_name(std::filesystem::path(path).stem().string());
      const std::string name = m.name();
      if (named_.contains(name))
        throw usage_error("--map " + path + ": a map named \"" + name + "\" was already given");
      listing.push_back(map_listing(m));
      named_.emplace(
          name, std::make_shared<const pipeline::prepared_map>(std::move(m), parts_.grounding));
    }
    listing_ = json{{"maps", listing}}.dump();
  }

  std::size_t size() const noexcept { return named_.size(); }

  /// GET /api/maps.
  const std::string& listing() const noexcept { return listing_; }

  /// The request's "map" member: absent or null (no map), a name given with --map, or an
  /// inline map object (DESIGN §3).
  std::shared_ptr<const pipeline::prepared_map> resolve(const json& request) {
    auto it = request.find("map");
    if (it == request.end() || it->is_null())
      return nullptr;
    if (it->is_string()) {
      auto m = named_.find(it->get<std::string>());
      if (m == named_.end()) {
        throw http_error(404, "input",
                         "unknown map \"" + it->get<std::string>() + "\" (see GET /api/maps)");
      }
      return m->second;
    }
    if (it->is_object())
      return inline_map(*it);
    report_bad_request("field \"map\" must be a map name or a map object");
  }

 private:
  std::shared_ptr<const pipeline::prepared_map> inline_map(const json& object) {
    std::string text = object.dump();
    {
      std::lock_guard lock(mutex_);
      for (auto e = recent_.begin(); e != recent_.end(); ++e) {
        if (e->first == text) {
          recent_.splice(recent_.begin(), recent_, e);
          return recent_.front().second;
        }
      }
    }
    // Prepare outside the lock: two threads may prepare the same map, which is harmless.
    auto m = maps::parse_semantic_map(text);
    if (!m.ok())
      report_unprocessable("field \"map\": " + m.message());
    auto prepared =
        std::make_shared<const pipeline::prepared_map>(std::move(m.value), parts_.grounding);
    std::lock_guard lock(mutex_);
    recent_.emplace_front(std::move(text), prepared);
    if (recent_.size() > inline_map_cache_size)
      recent_.pop_back();
    return prepared;
  }

  const pipeline::components& parts_;
  std::map<std::string, std::shared_ptr<const pipeline::prepared_map>> named_;
  std::string listing_;
  std::mutex mutex_;
  std::list<std::pair<std::string, std::shared_ptr<const pipeline::prepared_map>>> recent_;
};

/// The routes' shared state; every member is safe to use from several threads.
struct service {
  std::shared_ptr<const pipeline::components> parts;
  pipeline::pipeline pl;
  map_store maps;

  std::string health() const {
    json warnings = json::array();
    for (const auto& w : parts->warnings) warnings.push_back(w);
    return json{{"status", "ok"},
                {"version", "0.1.0"},
                {"maps", maps.size()},
                {"model", json::parse(pipeline::model_json(parts->lifted_model))},
                {"warnings", warnings}}
        .dump();
  }

  /// POST /api/translate {"command", "map"?}.
  std::string translate(const httplib::Request& req) {
    const json j = parse_body(req, {"command", "map"});
    auto command = string_field(j, "command");
    if (!command)
      report_bad_request("missing field \"command\"");
    auto map = maps.resolve(j);
    return pipeline::translation_json(pl.translate(checked_command(*command), map.get()));
  }

  /// POST /api/plan {"command" | "ltl", "map", "steps"?}.
  std::string plan(const httplib::Request& req) {
    const json j = parse_body(req, {"command", "ltl", "map", "steps"});
    auto command = string_field(j, "command");
    auto formula_text = string_field(j, "ltl");
    if (command.has_value() == formula_text.has_value())
      report_bad_request("give \"command\" or \"ltl\", not both and not neither");
    planning::plan_options opt;
    const std::string steps = string_field(j, "steps").value_or("entering");
    if (steps == "raw") {
      opt.steps = planning::step_semantics::raw;
    } else if (steps != "entering") {
      report_bad_request("field \"steps\" must be \"entering\" or \"raw\", not \"" + steps + "\"");
    }
    if (command)
      checked_command(*command);
    if (!j.contains("map") || j["map"].is_null())
      report_bad_request("missing field \"map\"");
    auto map = maps.resolve(j);
    if (!map->map().has_graph())
      report_unprocessable("the map has no \"graph\" to plan on");

    if (formula_text) {
      auto f = ltl::parse_formula(*formula_text);
      if (!f.ok())
        report_unprocessable("field \"ltl\": " + f.message());
      const auto r = planning::plan(map->map(), f.value, opt);
      return pipeline::plan_json(map->map(), f.value, r, steps);
    }
    const auto t = pl.translate(*command, map.get());
    if (!t.formula) {
      // Nothing to plan for: the translation says which place could not be grounded.
      return pipeline::ungrounded_plan_json(t);
    }
    const auto r = planning::plan(map->map(), *t.formula, opt);
    return pipeline::plan_json(map->map(), *t.formula, r, steps, &t);
  }
};

/// Runs `body` and answers with its JSON, or with the error its exception maps to.
void answer(httplib::Response& res, const std::function<std::string()>& body) {
  try {
    send_json(res, 200, body());
  } catch (const http_error& e) {
    send_error(res, e.status, e.what(), e.kind);
  } catch (const error& e) {
    send_error(res, http_status(e.which()), e.what(), kind_name(e.which()));
  } catch (const std::invalid_argument& e) {
    send_error(res, 422, e.what(), "input");
  } catch (const std::bad_alloc&) {
    send_error(res, 503, "out of memory", "limit");
  } catch (const std::exception& e) {
    send_error(res, 500, e.what(), "internal");
  }
}

/// Path -> the methods it answers (for 405 and its Allow header).
const std::map<std::string, std::string>& routes() {
  static const std::map<std::string, std::string> r{{"/", "GET"},
                                                    {"/api/health", "GET"},
                                                    {"/api/maps", "GET"},
                                                    {"/api/translate", "POST"},
                                                    {"/api/plan", "POST"}};
  return r;
}

void install_routes(httplib::Server& svr, service& s) {
  svr.Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(std::string(serve_page), "text/html; charset=utf-8");
  });
  svr.Get("/api/health", [&s](const httplib::Request&, httplib::Response& res) {
    answer(res, [&] { return s.health(); });
  });
  svr.Get("/api/maps", [&s](const httplib::Request&, httplib::Response& res) {
    answer(res, [&] { return s.maps.listing(); });
  });
  svr.Post("/api/translate", [&s](const httplib::Request& req, httplib::Response& res) {
    answer(res, [&] { return s.translate(req); });
  });
  svr.Post("/api/plan", [&s](const httplib::Request& req, httplib::Response& res) {
    answer(res, [&] { return s.plan(req); });
  });
  // Errors httplib answers itself (no route, body too large, unreadable request) get the same
  // JSON shape as ours; responses that already have a body are left alone.
  svr.set_error_handler(
      httplib::Server::HandlerWithResponse([](const httplib::Request& req, httplib::Response& res) {
        if (!res.body.empty())
          return httplib::Server::HandlerResponse::Unhandled;
        if (res.status == 404) {
          if (auto r = routes().find(req.path); r != routes().end()) {
            res.set_header("Allow", r->second);
            send_error(res, 405, req.method + " " + req.path + ": use " + r->second, "input");
          } else {
            send_error(res, 404, "no such route: " + req.path, "input");
          }
        } else if (res.status == 413) {
          send_error(res, 413,
                     "the request body is larger than " + std::to_string(max_body_bytes) + " bytes",
                     "limit");
        } else {
          send_error(res, res.status, "HTTP " + std::to_string(res.status),
                     res.status >= 500 ? "internal" : "input");
        }
        return httplib::Server::HandlerResponse::Handled;
      }));
  svr.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        std::string what = "unexpected error";
        try {
          std::rethrow_exception(ep);
        } catch (const std::exception& e) {
          what = e.what();
        } catch (...) {
        }
        send_error(res, 500, what, "internal");
      });
}

/// Stops `svr` on SIGINT or SIGTERM. The signals are blocked in every thread (call this before
/// any thread starts) and waited for here, so no handler runs in signal context.
class signal_stopper {
 public:
  signal_stopper() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set_, nullptr);
  }

  void watch(httplib::Server& svr) {
    thread_ = std::thread([this, &svr] {
      const timespec tick{0, 100'000'000};
      const auto tick_duration = std::chrono::milliseconds(10);
      while (!done_) {
        if (sigtimedwait(&set_, nullptr, &tick) > 0) {
          // stop() does nothing before listen_after_bind() has started; wait for it.
          while (!svr.is_running() && !done_) std::this_thread::sleep_for(tick_duration);
          svr.stop();
          return;
        }
      }
    });
  }

  ~signal_stopper() {
    done_ = true;
    if (thread_.joinable())
      thread_.join();
  }

 private:
  sigset_t set_;
  std::atomic<bool> done_ = false;
  std::thread thread_;
};

int run(const serve_args& a) {
  if (a.port < 0 || a.port > 65535)
    throw usage_error("--port: expected 0..65535");
  if (a.decode.beam < 1)
    throw usage_error("--beam: must be at least 1");
  signal_stopper stopper;  // first, so that every thread started below inherits the mask
  auto parts = load_pipeline_components(a.models);
  service s{parts,
            pipeline::pipeline(parts, {.decode = a.decode}),
            map_store(*parts, a.maps)};

  httplib::Server svr;
  if (a.threads > 0) {
    const unsigned n = a.threads;
    // httplib owns the queue it gets from this factory.
    svr.new_task_queue = [n] { return new httplib::ThreadPool(n); };
  }
  // httplib's default also sets SO_REUSEPORT, which would let a second server share a port in
  // use; keep only SO_REUSEADDR so that "port in use" is an error.
  svr.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  svr.set_payload_max_length(max_body_bytes);
  svr.set_read_timeout(10);
  svr.set_write_timeout(10);
  install_routes(svr, s);
  if (!a.quiet) {
    svr.set_logger([](const httplib::Request& req, const httplib::Response& res) {
      // One write per line, so that lines from different threads do not interleave.
      std::cerr << ("lang2ltl serve: " + req.method + " " + req.path + " "
                    + std::to_string(res.status) + "\n");
    });
  }

  const int port =
      a.port == 0 ? svr.bind_to_any_port(a.host) : (svr.bind_to_port(a.host, a.port) ? a.port : -1);
  if (port < 0) {
    throw usage_error("serve: cannot listen on " + a.host + ":" + std::to_string(a.port));
  }
  stopper.watch(svr);
  std::cout << "listening on http://" << a.host << ":" << port << std::endl;
  if (!svr.listen_after_bind())
    throw usage_error("serve: the server stopped unexpectedly");
  std::cerr << "lang2ltl serve: stopped\n";
  return exit_ok;
}

}  // namespace

command add_serve(CLI::App& root) {
  command c;
  auto a = std::make_shared<serve_args>();
  c.app = root.add_subcommand(
      "serve",
      "Serve the pipeline over HTTP: a JSON API (GET /api/health, GET /api/maps, POST "
      "/api/translate, POST /api/plan; see docs/serve.md) and, at /, a page that translates a "
      "command and draws its plan on the map. Prints \"listening on http://HOST:PORT\" once it "
      "accepts connections; SIGINT or SIGTERM stop it.");
  c.app->add_option("--port", a->port, "TCP port (0: any free port; default 8080)");
  c.app->add_option("--host", a->host, "address to listen on (default 127.0.0.1)");
  c.app->add_option("--map", a->maps, "semantic map JSON file to offer by its name (repeatable)")
      ->allow_extra_args(false);
  c.app->add_option("--threads", a->threads, "worker threads (0: httplib's default)");
  add_reading_options(c.app, a->decode);
  c.app->add_flag("--quiet", a->quiet, "do not log requests on stderr");
  add_model_options(c.app, a->models);
  c.app->footer([] {
    return std::string(
        "Bad requests are answered 4xx with {\"error\", \"kind\"} and the server goes on; exit "
        "status 0 after SIGINT or SIGTERM, 2 when it cannot start (bad map, port in use).");
  });
  c.run = [a]() -> int { return run(*a); };
  return c;
}

}  // namespace lang2ltl::apps
