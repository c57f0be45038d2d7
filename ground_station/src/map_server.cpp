#include "convoy/gs/map_server.h"

#include <httplib.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "convoy/gs/map_assets.h"

namespace convoy::gs {

namespace {

void json_reply(httplib::Response& res, int status, const nlohmann::json& body) {
  res.status = status;
  res.set_content(body.dump(), "application/json");
}

void error_reply(httplib::Response& res, int status, const std::string& what) {
  json_reply(res, status, {{"error", what}});
}

}  // namespace

MapServer::MapServer(MapServerOptions options, nlohmann::json info, CommandHook hook)
    : options_(std::move(options)),
      hook_(std::move(hook)),
      http_(std::make_unique<httplib::Server>()),
      info_(std::move(info)) {
  if (!(options_.push_hz > 0.0) || options_.push_hz > 100.0) {
    throw std::invalid_argument("map server: push_hz must be in (0, 100], not " +
                                std::to_string(options_.push_hz));
  }
  info_["allow_commands"] = options_.allow_commands;
  info_["push_hz"] = options_.push_hz;
  routes();
}

MapServer::~MapServer() {
  stop();
}

void MapServer::routes() {
  httplib::Server& s = *http_;
  s.set_payload_max_length(options_.max_body_bytes);
  s.set_keep_alive_timeout(2);
  s.set_read_timeout(5);
  s.set_write_timeout(5);
  for (const MapAsset& a : map_assets()) {
    const std::string path = a.path;
    s.Get(path == "/index.html" ? "/" : path,
          [&a](const httplib::Request&, httplib::Response& res) {
            res.set_content(a.body.data(), a.body.size(), a.content_type);
            res.set_header("Cache-Control", "no-store");
          });
  }
  s.Get("/api/info", [this](const httplib::Request&, httplib::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    json_reply(res, 200, info_);
  });
  s.Get("/api/frames", [this](const httplib::Request& req, httplib::Response& res) {
    double since = -1e300;
    if (req.has_param("since")) {
      const std::string text = req.get_param_value("since");
      std::size_t used = 0;
      try {
        since = std::stod(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != text.size() || text.empty() || !std::isfinite(since)) {
        error_reply(res, 400, "since: want sim seconds, not '" + text.substr(0, 40) + "'");
        return;
      }
    }
    res.set_content(frames_since(since), "application/json");
  });
  s.Get("/api/events", [this](const httplib::Request&, httplib::Response& res) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (info_.value("mode", std::string()) != "live") {
        error_reply(res, 404, "no live stream: this server replays a log");
        return;
      }
    }
    if (++streams_ > options_.max_streams) {
      --streams_;
      error_reply(res, 503, "too many event streams open");
      return;
    }
    res.set_header("Cache-Control", "no-store");
    auto last_seq = std::make_shared<std::uint64_t>(0);
    const auto period = std::chrono::duration<double>(1.0 / options_.push_hz);
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, last_seq, period](std::size_t, httplib::DataSink& sink) {
          std::string message;
          {
            std::unique_lock<std::mutex> lock(mutex_);
            changed_.wait_for(lock, std::chrono::seconds(1), [&] {
              return stopping_ || (newest_seq_ != *last_seq && !frames_.empty());
            });
            if (stopping_) {
              sink.done();
              return true;
            }
            if (newest_seq_ == *last_seq || frames_.empty()) {
              message = ": idle\n\n";  // a comment: finds a client that went away
            } else {
              message = "data: " + frames_.back().second + "\n\n";
              *last_seq = newest_seq_;
            }
          }
          if (!sink.write(message.data(), message.size())) return false;
          // At most push_hz frames a second, however fast the sim runs.
          std::unique_lock<std::mutex> lock(mutex_);
          changed_.wait_for(lock, period, [&] { return stopping_; });
          return true;
        },
        [this](bool) { --streams_; });
  });
  s.Post("/api/command", [this](const httplib::Request& req, httplib::Response& res) {
    if (!options_.allow_commands) {
      error_reply(res, 403, "commands are off: start convoy_gs serve with --allow-commands");
      return;
    }
    nlohmann::json body;
    try {
      body = nlohmann::json::parse(req.body);
    } catch (const nlohmann::json::exception&) {
      error_reply(res, 400, "body: want JSON {\"kind\": \"halt\" | \"resume\", \"vehicle\": \"\"}");
      return;
    }
    if (!body.is_object() || !body.contains("kind") || !body["kind"].is_string()) {
      error_reply(res, 400, "body: want a string \"kind\"");
      return;
    }
    const std::string kind_text = body["kind"].get<std::string>();
    const auto kind = fleet::command_kind_from_string(kind_text);
    if (!kind || *kind == fleet::GroundCommandKind::kReturn) {
      error_reply(res, 400, "kind: want halt or resume, not '" + kind_text.substr(0, 40) + "'");
      return;
    }
    std::string vehicle;
    if (body.contains("vehicle")) {
      if (!body["vehicle"].is_string() || body["vehicle"].get<std::string>().size() > 64) {
        error_reply(res, 400, "vehicle: want a vehicle's name, or \"\" for every vehicle");
        return;
      }
      vehicle = body["vehicle"].get<std::string>();
    }
    const CommandReply reply = hook_(*kind, vehicle);
    json_reply(res, reply.status, reply.body);
  });
  s.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;  // a handler's own reply
    const std::string what = res.status == 404   ? "no such page: " + req.path.substr(0, 80)
                             : res.status == 413 ? "request body too large"
                                                 : "bad request";
    error_reply(res, res.status, what);
  });
  s.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        std::string what = "internal error";
        try {
          if (ep) std::rethrow_exception(ep);
        } catch (const std::exception& e) {
          what = e.what();
        } catch (...) {
        }
        error_reply(res, 500, what);
      });
}

void MapServer::start() {
  const bool bound = options_.port == 0 ? (port_ = http_->bind_to_any_port(options_.bind)) > 0
                                        : http_->bind_to_port(options_.bind, options_.port);
  if (!bound) {
    throw std::runtime_error("cannot listen on " + options_.bind + ":" +
                             std::to_string(options_.port) +
                             " (in use, or not an address of this machine)");
  }
  if (options_.port != 0) port_ = options_.port;
  thread_ = std::thread([this] { http_->listen_after_bind(); });
}

void MapServer::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  http_->stop();
  if (thread_.joinable()) thread_.join();
}

void MapServer::push(const MapFrame& frame) {
  std::string json = frame_to_json(frame).dump();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    frames_.emplace_back(frame.t_s, std::move(json));
    while (frames_.size() > options_.max_frames) frames_.pop_front();
    ++newest_seq_;
  }
  changed_.notify_all();
}

void MapServer::set_frames(const std::vector<MapFrame>& frames) {
  std::deque<std::pair<double, std::string>> all;
  for (const MapFrame& f : frames) all.emplace_back(f.t_s, frame_to_json(f).dump());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    frames_ = std::move(all);
    ++newest_seq_;
  }
  changed_.notify_all();
}

void MapServer::set_info(const std::string& key, nlohmann::json value) {
  std::lock_guard<std::mutex> lock(mutex_);
  info_[key] = std::move(value);
}

std::string MapServer::frames_since(double since_s) const {
  std::string out = "[";
  std::lock_guard<std::mutex> lock(mutex_);
  bool first = true;
  for (const auto& [t, json] : frames_) {
    if (t <= since_s) continue;
    if (!first) out += ',';
    out += json;
    first = false;
  }
  out += ']';
  return out;
}

}  // namespace convoy::gs
