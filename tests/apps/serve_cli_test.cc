// SPDX-License-Identifier: MIT
// `lang2ltl serve` end to end: each test starts the built binary on a free port (--port 0),
// waits for its "listening on" line, talks to it with httplib's client, and stops it with
// SIGTERM at the end (SIGKILL if it does not stop), so no server outlives its test.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/cli_runner.hh"

namespace {

using nlohmann::json;

std::string house() {
  return std::string(L2L_SHARED_DIR) + "/data/maps/indoor_house.json";
}

std::string office() {
  return std::string(L2L_SHARED_DIR) + "/data/maps/indoor_office.json";
}

/// A running `lang2ltl serve --port 0 ARGS...`; stopped (and reaped) by the destructor.
class server {
 public:
  explicit server(std::vector<std::string> args) {
    static int counter = 0;
    log_path_ = (std::filesystem::temp_directory_path()
                 / ("l2l_serve_test_" + std::to_string(getpid()) + "_" + std::to_string(++counter)
                    + ".log"))
                    .string();
    int out[2];
    if (pipe2(out, O_CLOEXEC) != 0)
      return;
    args.insert(args.begin(), {std::string(L2L_BINARY_DIR) + "/lang2ltl", "serve", "--port", "0"});
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], STDOUT_FILENO);
      const int err = open(log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (err >= 0)
        dup2(err, STDERR_FILENO);
      close(out[0]);
      close(out[1]);
      execv(argv[0], argv.data());
      _exit(127);
    }
    close(out[1]);
    out_ = out[0];
    if (pid_ > 0)
      port_ = wait_for_port();
  }

  ~server() {
    stop(SIGTERM);
    if (out_ >= 0)
      close(out_);
    std::filesystem::remove(log_path_);
  }

  server(const server&) = delete;
  server& operator=(const server&) = delete;

  /// The port from the "listening on" line; 0 when the server did not get that far.
  int port() const { return port_; }

  /// What the server wrote on stderr so far.
  std::string log() const {
    std::ifstream in(log_path_);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  /// Sends `sig` and waits up to 20 s for the exit (then SIGKILL); the exit status, or -1 when
  /// it did not exit normally.
  int stop(int sig) {
    if (pid_ <= 0)
      return status_;
    kill(pid_, sig);
    int st = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    pid_t r = 0;
    while ((r = waitpid(pid_, &st, WNOHANG)) == 0 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (r == 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, &st, 0);
      status_ = -1;
    } else {
      status_ = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    }
    pid_ = -1;
    return status_;
  }

  /// A client with timeouts, so that a hung server fails the test instead of hanging it.
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_connection_timeout(std::chrono::seconds(10));
    c.set_read_timeout(std::chrono::seconds(60));
    c.set_write_timeout(std::chrono::seconds(30));
    return c;
  }

 private:
  /// Reads stdout until "listening on http://HOST:PORT\n" (at most 120 s: models load first).
  int wait_for_port() {
    const std::string marker = "listening on http://";
    std::string text;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (std::chrono::steady_clock::now() < deadline) {
      pollfd p{out_, POLLIN, 0};
      if (poll(&p, 1, 200) <= 0)
        continue;
      char buf[256];
      const ssize_t n = read(out_, buf, sizeof buf);
      if (n <= 0)
        return 0;  // the server exited
      text.append(buf, static_cast<std::size_t>(n));
      const auto at = text.find(marker);
      const auto eol = text.find('\n', at == std::string::npos ? 0 : at);
      if (at != std::string::npos && eol != std::string::npos) {
        const auto colon = text.rfind(':', eol);
        return std::stoi(text.substr(colon + 1, eol - colon - 1));
      }
    }
    return 0;
  }

  pid_t pid_ = -1;
  int out_ = -1;
  int port_ = 0;
  int status_ = -1;
  std::string log_path_;
};

/// A response's status and body as JSON (null when the body is not JSON).
struct reply {
  int status = 0;
  std::string content_type;
  std::string body;
  json j;
};

reply to_reply(const httplib::Result& r) {
  reply out;
  if (!r)
    return out;
  out.status = r->status;
  out.content_type = r->get_header_value("Content-Type");
  out.body = r->body;
  out.j = json::parse(r->body, nullptr, false);
  return out;
}

reply post(const server& s, const std::string& path, const std::string& body) {
  auto c = s.client();
  return to_reply(c.Post(path.c_str(), body, "application/json"));
}

reply get(const server& s, const std::string& path) {
  auto c = s.client();
  return to_reply(c.Get(path.c_str()));
}

/// Starts a server with the house map, failing the test when it does not come up.
#define START_SERVER(name, ...)                       \
  server name(std::vector<std::string>{__VA_ARGS__}); \
  ASSERT_GT(name.port(), 0) << "server did not start:\n" << name.log()

TEST(ServeCli, HealthAndStopsCleanlyOnSigterm) {
  START_SERVER(s, "--map", house());
  auto r = get(s, "/api/health");
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.content_type, "application/json");
  EXPECT_EQ(r.j["status"], "ok");
  EXPECT_EQ(r.j["maps"], 1);
  // the model it serves: the shipped default, trained on every human row
  EXPECT_EQ(r.j["model"]["split"], "all");
  EXPECT_GE(r.j["model"]["translators"], 1);
  EXPECT_EQ(r.j["model"]["pattern_classifier"], true);
  EXPECT_EQ(s.stop(SIGTERM), 0) << s.log();
}

TEST(ServeCli, StopsCleanlyOnSigint) {
  START_SERVER(s, "--quiet");
  ASSERT_EQ(get(s, "/api/health").status, 200);
  EXPECT_EQ(s.stop(SIGINT), 0) << s.log();
  EXPECT_NE(s.log().find("stopped"), std::string::npos) << s.log();
}

TEST(ServeCli, ListsTheMapsForDrawing) {
  START_SERVER(s, "--map", house(), "--map", office());
  auto r = get(s, "/api/maps");
  ASSERT_EQ(r.status, 200) << r.body;
  ASSERT_EQ(r.j["maps"].size(), 2u) << r.body;
  const json* h = nullptr;
  for (const auto& m : r.j["maps"])
    if (m["name"] == "indoor_house")
      h = &m;
  ASSERT_NE(h, nullptr) << r.body;
  const auto& g = (*h)["graph"];
  EXPECT_EQ(g["start"], "entrance");
  EXPECT_EQ(g["nodes"].size(), 11u);
  EXPECT_EQ(g["edges"].size(), 11u);  // undirected edges listed once
  bool couch = false;
  for (const auto& n : g["nodes"]) {
    if (n["id"] == "couch") {
      couch = true;
      EXPECT_EQ(n["xy"], json::array({0, 6}));
      EXPECT_EQ(n["landmarks"], json::array({"couch"}));
    }
  }
  EXPECT_TRUE(couch);
  bool desk = false;
  for (const auto& l : (*h)["landmarks"])
    desk |= l["key"] == "desk A" && l["proposition"] == "desk_a";
  EXPECT_TRUE(desk) << r.body;
}

TEST(ServeCli, TranslateWithNamedMapMatchesTheCli) {
  START_SERVER(s, "--map", house());
  const std::string command = "go to the couch, avoid the doorway";
  auto r = post(s, "/api/translate", json{{"command", command}, {"map", "indoor_house"}}.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.content_type, "application/json");
  auto cli = lang2ltl::test::run_lang2ltl("translate --json --map " + house() + " '" + command
                                          + "' 2>/dev/null");
  ASSERT_EQ(cli.status, 0) << cli.out;
  EXPECT_EQ(r.j, json::parse(cli.out));  // exactly pipeline::translation_json
  EXPECT_EQ(r.j["propositions"]["couch"], "couch") << r.body;
  EXPECT_EQ(r.j["propositions"]["doorway"], "doorway") << r.body;
  ASSERT_EQ(r.j["spans"].size(), 2u) << r.body;
  EXPECT_EQ(r.j["spans"][0]["landmark"], "couch");
  EXPECT_FALSE(r.j["explanation"].get<std::string>().empty());
}

TEST(ServeCli, TranslateWithInlineMapAndWithoutMap) {
  START_SERVER(s, "--quiet");
  const json map{{"name", "yard"},
                 {"landmarks", {{"red mailbox", json::object()}, {"oak tree", json::object()}}}};
  auto r =
      post(s, "/api/translate", json{{"command", "go to the red mailbox"}, {"map", map}}.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.j["ltl"], "F red_mailbox") << r.body;
  EXPECT_EQ(r.j["propositions"]["red_mailbox"], "red mailbox");
  // The same inline map again (prepared once, then cached) with another command.
  r = post(s, "/api/translate", json{{"command", "go to the oak tree"}, {"map", map}}.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.j["propositions"]["oak_tree"], "oak tree") << r.body;
  // Without a map, places become propositions named after their text.
  r = post(s, "/api/translate", json{{"command", "go to the couch"}}.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.j["spans"].size(), 1u) << r.body;
  EXPECT_TRUE(r.j["ltl"].is_string()) << r.body;
}

TEST(ServeCli, PlanReturnsAWalk) {
  START_SERVER(s, "--map", house());
  auto r =
      post(s, "/api/plan", json{{"ltl", "F desk_a & F couch"}, {"map", "indoor_house"}}.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.j["status"], "plan");
  ASSERT_FALSE(r.j["prefix"].empty());
  EXPECT_EQ(r.j["prefix"][0], "entrance");
  EXPECT_EQ(r.j["cycle"], json::array({"couch"}));
  EXPECT_EQ(r.j["steps_semantics"], "entering");
  auto cli = lang2ltl::test::run_lang2ltl("plan --json --map " + house()
                                          + " --ltl 'F desk_a & F couch' 2>/dev/null");
  EXPECT_EQ(r.j, json::parse(cli.out));  // exactly pipeline::plan_json

  r = post(s, "/api/plan",
           json{{"command", "go to the couch"}, {"map", "indoor_house"}, {"steps", "raw"}}.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.j["status"], "plan");
  EXPECT_EQ(r.j["ltl"], "F couch");
  EXPECT_EQ(r.j["steps_semantics"], "raw");
  EXPECT_EQ(r.j["cycle"], json::array({"couch"}));
  EXPECT_EQ(r.j["spans"][0]["landmark"], "couch");

  r = post(s, "/api/plan",
           json{{"ltl", "F kitchen_counter & G !doorway"}, {"map", "indoor_house"}}.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.j["status"], "unsat");
  EXPECT_EQ(r.j["cause"], "map_conflict");
  EXPECT_NE(r.j["reason"].get<std::string>().find("passes doorway"), std::string::npos) << r.body;
}

TEST(ServeCli, PlanForACommandThatCannotBeGroundedSaysWhy) {
  START_SERVER(s, "--map", house());
  auto r =
      post(s, "/api/plan", json{{"command", "go to the desk"}, {"map", "indoor_house"}}.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.j["status"], "ungrounded") << r.body;
  EXPECT_TRUE(r.j["ltl"].is_null());
  EXPECT_FALSE(r.j.contains("prefix")) << r.body;
  ASSERT_EQ(r.j["spans"].size(), 1u) << r.body;
  EXPECT_EQ(r.j["spans"][0]["status"], "ambiguous");  // desk A or desk B
  EXPECT_NE(r.j["reason"].get<std::string>().find("could be grounded"), std::string::npos);
}

TEST(ServeCli, PlanOnAnInlineMap) {
  START_SERVER(s, "--quiet");
  const json map = json::parse(R"({"name": "line", "landmarks": {"a": {}, "b": {}},
    "graph": {"start": "s", "nodes": [{"id": "s", "xy": [0, 0]},
      {"id": "na", "landmark": "a", "xy": [1, 0]}, {"id": "nb", "landmark": "b", "xy": [2, 0]}],
      "edges": [["s", "na"], ["na", "nb"]]}})");
  auto r = post(s, "/api/plan", json{{"ltl", "F b"}, {"map", map}}.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.j["status"], "plan");
  EXPECT_EQ(r.j["prefix"], json::array({"s", "na"}));
  EXPECT_EQ(r.j["cycle"], json::array({"nb"}));
  EXPECT_EQ(r.j["xy"].size(), 3u) << r.body;
}

TEST(ServeCli, ServesTheSelfContainedPage) {
  START_SERVER(s, "--map", house());
  auto r = get(s, "/");
  ASSERT_EQ(r.status, 200);
  EXPECT_EQ(r.content_type.rfind("text/html", 0), 0u) << r.content_type;
  EXPECT_NE(r.body.find("<svg"), std::string::npos);
  EXPECT_NE(r.body.find("/api/plan"), std::string::npos);
  EXPECT_NE(r.body.find("/api/maps"), std::string::npos);
  // No external assets: no script or style sheet fetched from elsewhere.
  EXPECT_EQ(r.body.find("<script src"), std::string::npos);
  EXPECT_EQ(r.body.find("<link"), std::string::npos);
  EXPECT_EQ(r.body.find("https://"), std::string::npos);
}

struct bad_case {
  std::string method, path, body;
  int status;
  std::string kind;
  std::string message_part;  ///< expected in "error" ("" = any)
};

TEST(ServeCli, BadInputGetsJsonErrorsAndTheServerGoesOn) {
  START_SERVER(s, "--map", house());
  const std::string good = json{{"command", "go to the couch"}, {"map", "indoor_house"}}.dump();
  const std::string bad_map = R"({"command": "go to a", "map": {"name": "x", "landmarks":
    {"a": {}}, "graph": {"start": "s", "nodes": [{"id": "s", "landmark": "a"}],
    "edges": [["s", "t"]]}}})";
  const std::string no_graph = R"({"ltl": "F a", "map": {"name": "x", "landmarks": {"a": {}}}})";
  const std::vector<bad_case> cases{
      {"POST", "/api/translate", "{not json", 400, "input", "not valid JSON"},
      {"POST", "/api/translate", "", 400, "input", "not valid JSON"},
      {"POST", "/api/translate", "[1, 2]", 400, "input", "JSON object"},
      {"POST", "/api/translate", "{}", 400, "input", "missing field \"command\""},
      {"POST", "/api/translate", R"({"command": 5})", 400, "input", "must be a string"},
      {"POST", "/api/translate", R"({"command": "go home", "colour": 1})", 400, "input",
       "unknown field \"colour\""},
      {"POST", "/api/translate", R"({"command": ""})", 400, "input", "empty"},
      {"POST", "/api/translate", R"({"command": "  \n "})", 400, "input", "empty"},
      {"POST", "/api/translate", "{\"command\": \"go to the caf\xc3\"}", 400, "input", "JSON"},
      {"POST", "/api/translate", json{{"command", std::string(5000, 'a')}}.dump(), 413, "limit",
       "limit"},
      {"POST", "/api/translate", json{{"command", "go"}, {"map", std::string(3 << 20, 'x')}}.dump(),
       413, "limit", "larger than"},
      {"POST", "/api/translate", R"({"command": "go to the couch", "map": "nowhere"})", 404,
       "input", "unknown map \"nowhere\""},
      {"POST", "/api/translate", R"({"command": "go to the couch", "map": 42})", 400, "input",
       "\"map\""},
      {"POST", "/api/translate", bad_map, 422, "input", "graph.edges[0][1]: unknown node \"t\""},
      {"POST", "/api/plan", R"({"ltl": "F couch"})", 400, "input", "missing field \"map\""},
      {"POST", "/api/plan", R"({"map": "indoor_house"})", 400, "input", "not both"},
      {"POST", "/api/plan", R"({"ltl": "F couch", "command": "go", "map": "indoor_house"})", 400,
       "input", "not both"},
      {"POST", "/api/plan", R"({"ltl": "F (a &", "map": "indoor_house"})", 422, "input",
       "field \"ltl\""},
      {"POST", "/api/plan", R"({"ltl": "F couch", "map": "indoor_house", "steps": "sideways"})",
       400, "input", "\"steps\""},
      {"POST", "/api/plan", no_graph, 422, "input", "no \"graph\""},
      {"GET", "/api/translate", "", 405, "input", "use POST"},
      {"POST", "/api/health", "{}", 405, "input", "use GET"},
      {"DELETE", "/api/maps", "", 405, "input", "use GET"},
      {"GET", "/no/such/route", "", 404, "input", "no such route"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.method + " " + c.path + " " + c.body.substr(0, 80));
    auto cli = s.client();
    httplib::Result res = c.method == "GET" ? cli.Get(c.path.c_str())
                          : c.method == "POST"
                              ? cli.Post(c.path.c_str(), c.body, "application/json")
                              : cli.Delete(c.path.c_str());
    auto r = to_reply(res);
    EXPECT_EQ(r.status, c.status) << r.body;
    EXPECT_EQ(r.content_type, "application/json") << r.body;
    ASSERT_TRUE(r.j.is_object()) << r.body;
    EXPECT_EQ(r.j["kind"], c.kind) << r.body;
    ASSERT_TRUE(r.j["error"].is_string()) << r.body;
    EXPECT_NE(r.j["error"].get<std::string>().find(c.message_part), std::string::npos) << r.body;
    // ... and the server still answers a good request.
    auto ok = post(s, "/api/translate", good);
    EXPECT_EQ(ok.status, 200) << ok.body;
    EXPECT_EQ(ok.j["ltl"], "F couch") << ok.body;
  }
}

TEST(ServeCli, ConcurrentRequestsGetTheSameAnswers) {
  START_SERVER(s, "--map", house(), "--quiet");
  const std::vector<std::string> commands{"go to the couch", "visit desk A then the table",
                                          "go to the bookshelf", "always avoid the doorway"};
  std::vector<std::string> expected;
  for (const auto& c : commands) {
    auto r = post(s, "/api/translate", json{{"command", c}, {"map", "indoor_house"}}.dump());
    ASSERT_EQ(r.status, 200) << r.body;
    expected.push_back(r.body);
  }
  std::vector<std::vector<std::string>> got(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < got.size(); ++t) {
    threads.emplace_back([&, t] {
      for (int round = 0; round < 3; ++round)
        for (const auto& c : commands)
          got[t].push_back(
              post(s, "/api/translate", json{{"command", c}, {"map", "indoor_house"}}.dump()).body);
    });
  }
  for (auto& th : threads) th.join();
  for (const auto& g : got) {
    ASSERT_EQ(g.size(), 3 * commands.size());
    for (std::size_t i = 0; i < g.size(); ++i) EXPECT_EQ(g[i], expected[i % commands.size()]);
  }
}

TEST(ServeCli, BadStartupExitsTwo) {
  auto r = lang2ltl::test::run_lang2ltl("serve --port 0 --map /nonexistent/map.json 2>&1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("/nonexistent/map.json"), std::string::npos) << r.out;
  auto twice = lang2ltl::test::run_lang2ltl("serve --port 0 --map " + house() + " --map " + house()
                                            + " 2>&1");
  EXPECT_EQ(twice.status, 2);
  EXPECT_NE(twice.out.find("already given"), std::string::npos) << twice.out;
  EXPECT_EQ(lang2ltl::test::run_lang2ltl("serve --port 70000 2>&1").status, 2);
}

TEST(ServeCli, PortInUseExitsTwo) {
  START_SERVER(s, "--quiet");
  auto r = lang2ltl::test::run_lang2ltl("serve --port " + std::to_string(s.port()) + " 2>&1");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("cannot listen"), std::string::npos) << r.out;
  EXPECT_EQ(get(s, "/api/health").status, 200);
}

}  // namespace
