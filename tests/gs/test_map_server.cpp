// The map's HTTP server on loopback (a free port of its own): the page and API answer, bad
// requests get a 4xx and never a crash, commands go to the hook only when allowed, and a
// client that leaves mid-stream costs the server nothing.

#include <gtest/gtest.h>
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "convoy/gs/map_server.h"

namespace convoy::gs {
namespace {

MapFrame frame_at(double t_s) {
  MapFrame f;
  f.t_s = t_s;
  MapVehicle v;
  v.name = "abe";
  v.has_pose = true;
  v.x_m = t_s;
  f.vehicles.push_back(v);
  f.chain = {"abe"};
  return f;
}

struct Served {
  explicit Served(bool allow, const std::string& mode = "live") {
    MapServerOptions o;
    o.port = 0;
    o.allow_commands = allow;
    o.max_streams = 2;
    o.push_hz = 50.0;
    server = std::make_unique<MapServer>(
        o, nlohmann::json{{"mode", mode}, {"route", nlohmann::json::array()}},
        [this](fleet::GroundCommandKind kind, const std::string& vehicle) {
          ++commands;
          last_kind = kind;
          last_vehicle = vehicle;
          return CommandReply{200, {{"ok", true}, {"text", "done"}}};
        });
    server->start();
    client = std::make_unique<httplib::Client>("127.0.0.1", server->port());
    client->set_read_timeout(5);
  }
  std::unique_ptr<MapServer> server;
  std::unique_ptr<httplib::Client> client;
  std::atomic<int> commands{0};
  fleet::GroundCommandKind last_kind = fleet::GroundCommandKind::kReturn;
  std::string last_vehicle = "unset";
};

TEST(MapServer, ServesThePageTheInfoAndTheFrames) {
  Served s(false);
  auto page = s.client->Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<svg id=\"map\""), std::string::npos);
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html; charset=utf-8");
  for (const char* asset : {"/map.js", "/map.css"}) {
    auto r = s.client->Get(asset);
    ASSERT_TRUE(r) << asset;
    EXPECT_EQ(r->status, 200) << asset;
    EXPECT_FALSE(r->body.empty()) << asset;
  }
  auto info = s.client->Get("/api/info");
  ASSERT_TRUE(info);
  const auto j = nlohmann::json::parse(info->body);
  EXPECT_EQ(j["mode"], "live");
  EXPECT_EQ(j["allow_commands"], false);

  EXPECT_EQ(nlohmann::json::parse(s.client->Get("/api/frames")->body).size(), 0u);
  for (int i = 0; i < 4; ++i) s.server->push(frame_at(i));
  EXPECT_EQ(nlohmann::json::parse(s.client->Get("/api/frames")->body).size(), 4u);
  const auto since = nlohmann::json::parse(s.client->Get("/api/frames?since=1.5")->body);
  ASSERT_EQ(since.size(), 2u);
  EXPECT_DOUBLE_EQ(since[0]["t"].get<double>(), 2.0);
}

TEST(MapServer, BadRequestsGetA4xxAndTheServerGoesOn) {
  Served s(false);
  const auto status = [&](const char* path) {
    auto r = s.client->Get(path);
    return r ? r->status : -1;
  };
  EXPECT_EQ(status("/nothing-here"), 404);
  EXPECT_EQ(status("/../../etc/passwd"), 404);
  EXPECT_EQ(status("/%2e%2e/%2e%2e/etc/passwd"), 404);
  EXPECT_EQ(status("/map.js/../../../etc/passwd"), 404);
  EXPECT_EQ(status("/index.html"), 404);  // the page is at /
  EXPECT_EQ(status("/api/frames?since=abc"), 400);
  EXPECT_EQ(status("/api/frames?since=1e999"), 400);
  EXPECT_EQ(status("/api/frames?since="), 400);

  // Commands are off: 403, and the hook is never called.
  auto off = s.client->Post("/api/command", R"({"kind":"halt"})", "application/json");
  ASSERT_TRUE(off);
  EXPECT_EQ(off->status, 403);
  EXPECT_EQ(s.commands, 0);

  // A body far over the limit.
  auto big = s.client->Post("/api/command", std::string(1 << 20, 'x'), "application/json");
  ASSERT_TRUE(big);
  EXPECT_EQ(big->status, 413);
  EXPECT_EQ(status("/api/info"), 200);
}

TEST(MapServer, CommandsReachTheHookOnlyWhenAllowedAndWellFormed) {
  Served s(true);
  const auto post = [&](const std::string& body) {
    auto r = s.client->Post("/api/command", body, "application/json");
    return r ? r->status : -1;
  };
  EXPECT_EQ(post("not json"), 400);
  EXPECT_EQ(post("[1,2]"), 400);
  EXPECT_EQ(post(R"({"kind":7})"), 400);
  EXPECT_EQ(post(R"({"kind":"scuttle"})"), 400);
  EXPECT_EQ(post(R"({"kind":"return"})"), 400);  // not from the page
  EXPECT_EQ(post(R"({"kind":"halt","vehicle":42})"), 400);
  EXPECT_EQ(post(R"({"kind":"halt","vehicle":")" + std::string(100, 'a') + "\"}"), 400);
  EXPECT_EQ(s.commands, 0);

  EXPECT_EQ(post(R"({"kind":"halt"})"), 200);
  EXPECT_EQ(s.commands, 1);
  EXPECT_EQ(s.last_kind, fleet::GroundCommandKind::kHalt);
  EXPECT_EQ(s.last_vehicle, "");
  EXPECT_EQ(post(R"({"kind":"resume","vehicle":"abe"})"), 200);
  EXPECT_EQ(s.last_kind, fleet::GroundCommandKind::kResume);
  EXPECT_EQ(s.last_vehicle, "abe");
}

TEST(MapServer, EventsPushTheNewestFrameAndAClientLeavingMidStreamEndsOnlyItsStream) {
  Served s(false);
  s.server->push(frame_at(1.0));
  std::atomic<bool> stop_pushing{false};
  std::thread pusher([&] {
    for (int i = 2; i < 400 && !stop_pushing; ++i) {
      s.server->push(frame_at(i));
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  // A client that reads two events and hangs up.
  for (int round = 0; round < 3; ++round) {
    httplib::Client c("127.0.0.1", s.server->port());
    int events = 0;
    std::string seen;
    auto r = c.Get("/api/events", [&](const char* data, std::size_t n) {
      seen.append(data, n);
      std::size_t at = 0;
      events = 0;
      while ((at = seen.find("data: ", at)) != std::string::npos) {
        ++events;
        at += 6;
      }
      return events < 2;  // false: the client cancels, mid-stream
    });
    EXPECT_GE(events, 2) << seen.substr(0, 200);
    EXPECT_NE(seen.find("\"chain\":[\"abe\"]"), std::string::npos);
  }
  // The server still answers, and the streams of the clients that left are closed.
  auto info = s.client->Get("/api/info");
  ASSERT_TRUE(info);
  EXPECT_EQ(info->status, 200);
  for (int i = 0; i < 300 && s.server->streams() > 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(s.server->streams(), 0);
  stop_pushing = true;
  pusher.join();
}

TEST(MapServer, EventStreamsAreBoundedAndAReplayHasNone) {
  Served replay(false, "replay");
  auto r = replay.client->Get("/api/events");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);
  replay.server->set_frames({frame_at(0), frame_at(1), frame_at(2)});
  EXPECT_EQ(nlohmann::json::parse(replay.client->Get("/api/frames")->body).size(), 3u);

  Served live(false);
  live.server->push(frame_at(1.0));
  std::atomic<bool> done{false};
  std::vector<std::thread> readers;
  for (int i = 0; i < 2; ++i) {  // max_streams
    readers.emplace_back([&] {
      httplib::Client c("127.0.0.1", live.server->port());
      c.Get("/api/events", [&](const char*, std::size_t) { return !done; });
    });
  }
  for (int i = 0; i < 300 && live.server->streams() < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(live.server->streams(), 2);
  auto third = live.client->Get("/api/events");
  ASSERT_TRUE(third);
  EXPECT_EQ(third->status, 503);
  done = true;
  live.server->push(frame_at(2.0));  // wakes the streams, whose clients then hang up
  for (auto& t : readers) t.join();
}

TEST(MapServer, AnAddressItCannotListenOnIsAClearError) {
  MapServerOptions o;
  o.bind = "203.0.113.1";  // TEST-NET-3: not an address of this machine
  o.port = 18089;
  MapServer server(o, nlohmann::json{{"mode", "live"}}, nullptr);
  try {
    server.start();
    FAIL() << "started on an address that is not this machine's";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("203.0.113.1:18089"), std::string::npos) << e.what();
  }
  o.push_hz = 0.0;
  EXPECT_THROW(MapServer(o, nlohmann::json{}, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace convoy::gs
