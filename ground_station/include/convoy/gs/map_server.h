#pragma once
// The browser map's HTTP server (cpp-httplib, on threads of its own): the page and its assets
// from memory (nothing from disk, no CDN), the frames as JSON, live frames pushed to the page
// as Server-Sent Events at a bounded rate, and halt / resume through the caller's hook, only
// when commands are allowed. It binds to loopback unless told otherwise.
//
//   GET  /, /map.js, /map.css   the page
//   GET  /api/info              mode ("live" / "replay"), route, region, commands allowed, ...
//   GET  /api/frames?since=T    the frames kept (live: the newest max_frames) with t > T
//   GET  /api/events            live only: the newest frame, pushed at most push_hz a second
//   POST /api/command           {"kind": "halt" | "resume", "vehicle": ""} (403 unless allowed)
//
// Anything else is 404; a bad query or body 400; a body over max_body_bytes 413; more than
// max_streams open event streams 503. A client that goes away mid-stream only ends its stream.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "convoy/fleet/messages.h"
#include "convoy/gs/map_frame.h"

namespace httplib {
class Server;
}

namespace convoy::gs {

struct MapServerOptions {
  std::string bind = "127.0.0.1";
  int port = 8080;  ///< 0: any free port (port() tells which)
  double push_hz = 5.0;
  bool allow_commands = false;
  std::size_t max_frames = 7200;  ///< live frames kept for a page that opens mid-run
  int max_streams = 4;
  std::size_t max_body_bytes = 4096;
};

/// What a command did: the HTTP status and a JSON body for the page.
struct CommandReply {
  int status = 200;
  nlohmann::json body;
};
using CommandHook =
    std::function<CommandReply(fleet::GroundCommandKind kind, const std::string& vehicle)>;

class MapServer {
 public:
  /// info: what /api/info serves (the server adds "allow_commands" and "push_hz"). hook: runs
  /// a command on the caller's side; may block (it is called on an HTTP thread).
  MapServer(MapServerOptions options, nlohmann::json info, CommandHook hook);
  ~MapServer();
  MapServer(const MapServer&) = delete;
  MapServer& operator=(const MapServer&) = delete;

  /// Binds and serves on its own threads. Throws std::runtime_error naming bind:port when it
  /// cannot listen there.
  void start();
  /// Ends every stream and stops serving; waits for the server's threads.
  void stop();
  int port() const { return port_; }

  /// Live: keeps the frame (dropping the oldest past max_frames) and offers it to the streams.
  void push(const MapFrame& frame);
  /// Replay: the whole run at once.
  void set_frames(const std::vector<MapFrame>& frames);
  /// Replaces one field of /api/info (e.g. the route once the waypoint task is heard).
  void set_info(const std::string& key, nlohmann::json value);

  /// Event streams open now.
  int streams() const { return streams_; }

 private:
  void routes();
  std::string frames_since(double since_s) const;

  MapServerOptions options_;
  CommandHook hook_;
  std::unique_ptr<httplib::Server> http_;
  std::thread thread_;
  int port_ = 0;
  std::atomic<int> streams_{0};

  mutable std::mutex mutex_;  // everything below
  std::condition_variable changed_;
  nlohmann::json info_;
  std::deque<std::pair<double, std::string>> frames_;  // sim time, frame JSON
  std::uint64_t newest_seq_ = 0;
  bool stopping_ = false;
};

}  // namespace convoy::gs
