#include "convoy/network/scenario_loader.h"

#include <map>
#include <set>

#include "convoy/common/text_proto.h"
#include "convoy/common/validation.h"
#include "convoy/fleet/sanitize.h"
#include "network_scenario.pb.h"

namespace convoy::network {

namespace {

namespace pb = convoy::network_pb;
using google::protobuf::TextFormat;

constexpr double kDefaultQueueS = 0.5;

int line_of(const TextFormat::ParseInfoTree* tree, const google::protobuf::Message& parent,
            const char* field, int index) {
  if (tree == nullptr) return 0;
  const auto* f = parent.GetDescriptor()->FindFieldByName(field);
  const int line = tree->GetLocation(f, index).line;
  return line >= 0 ? line + 1 : 0;
}

const TextFormat::ParseInfoTree* nested(const TextFormat::ParseInfoTree* tree,
                                        const google::protobuf::Message& parent, const char* field,
                                        int index) {
  if (tree == nullptr) return nullptr;
  return tree->GetTreeForNested(parent.GetDescriptor()->FindFieldByName(field), index);
}

class Reader {
 public:
  Reader(std::string source, const pb::Scenario& file, const TextFormat::ParseInfoTree& tree)
      : source_(std::move(source)), file_(file), tree_(tree) {}

  Scenario read() {
    Scenario s;
    s.source = source_;
    s.name = file_.name();
    s.description = file_.description();
    s.seed = file_.seed() == 0 ? 1 : file_.seed();
    for (int i = 0; i < file_.set_size(); ++i) read_set(i);
    for (int i = 0; i < file_.phase_size(); ++i) s.phases.push_back(read_phase(i));
    s.validate();
    return s;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& message) const {
    throw ConfigError(source_ + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                      message);
  }

  void check_host(int line, const std::string& key, const std::string& host) const {
    if (!fleet::valid_vehicle_name(host)) {
      fail(line, key + " = " + quote_value(host) + ": not a host name ([A-Za-z0-9_-], 1-64)");
    }
    if (host == kSimServerHost) {
      fail(line, key + " = \"" + host + "\": the sim server's clock is never degraded");
    }
  }

  void read_set(int i) {
    const pb::HostSet& set = file_.set(i);
    const int line = line_of(&tree_, file_, "set", i);
    const std::string key = "set[" + std::to_string(i) + "]";
    check_host(line, key + ".name", set.name());
    if (sets_.count(set.name()) != 0) {
      fail(line, key + ".name = " + quote_value(set.name()) + ": declared twice");
    }
    if (set.host_size() == 0) fail(line, key + ".host: a set needs at least one host");
    std::vector<std::string> hosts;
    for (int j = 0; j < set.host_size(); ++j) {
      const std::string& h = set.host(j);
      check_host(line, key + ".host[" + std::to_string(j) + "]", h);
      if (sets_.count(h) != 0) {
        fail(line,
             key + ".host[" + std::to_string(j) + "] = " + quote_value(h) + ": sets do not nest");
      }
      hosts.push_back(h);
    }
    sets_[set.name()] = hosts;
  }

  std::vector<std::string> resolve(int line, const std::string& key,
                                   const google::protobuf::RepeatedPtrField<std::string>& names) {
    std::set<std::string> out;
    for (int k = 0; k < names.size(); ++k) {
      const std::string& n = names.Get(k);
      check_host(line, key + "[" + std::to_string(k) + "]", n);
      const auto it = sets_.find(n);
      if (it != sets_.end()) {
        out.insert(it->second.begin(), it->second.end());
      } else {
        out.insert(n);
      }
    }
    return {out.begin(), out.end()};
  }

  Phase read_phase(int i) {
    const pb::Phase& p = file_.phase(i);
    Phase out;
    out.line = line_of(&tree_, file_, "phase", i);
    out.start_s = p.at_s();
    out.duration_s = p.for_s();
    out.period_s = p.every_s();
    out.until_s = p.until_s();
    const TextFormat::ParseInfoTree* ptree = nested(&tree_, file_, "phase", i);
    if (p.link_size() == 0) fail(out.line, "phase[" + std::to_string(i) + "]: has no link rule");
    for (int j = 0; j < p.link_size(); ++j) {
      const pb::Link& l = p.link(j);
      LinkRule r;
      r.line = line_of(ptree, p, "link", j);
      if (r.line == 0) r.line = out.line;
      const std::string key = "phase[" + std::to_string(i) + "].link[" + std::to_string(j) + "].";
      r.from = resolve(r.line, key + "from", l.from());
      r.to = resolve(r.line, key + "to", l.to());
      r.both_ways = l.both_ways();
      r.cut = l.cut();
      if (l.loss() != 0.0 && l.has_bursty_loss()) {
        fail(r.line, key + "loss: give loss or bursty_loss, not both");
      }
      if (l.loss() != 0.0) {
        r.loss.kind = LossModel::Kind::kBernoulli;
        r.loss.p = l.loss();
      } else if (l.has_bursty_loss()) {
        const pb::GilbertElliott& g = l.bursty_loss();
        r.loss.kind = LossModel::Kind::kGilbertElliott;
        r.loss.p_good_to_bad = g.p_good_to_bad();
        r.loss.p_bad_to_good = g.p_bad_to_good();
        r.loss.loss_good = g.loss_good();
        r.loss.loss_bad = g.loss_bad();
      }
      r.delay.delay_s = l.delay_ms() / 1e3;
      r.delay.jitter_s = l.jitter_ms() / 1e3;
      r.delay.reorder = l.reorder();
      r.duplicate_p = l.duplicate();
      if (l.has_cap()) {
        const pb::RateCap& c = l.cap();
        if (!(c.kbit_per_s() > 0.0)) {
          fail(r.line, key + "cap.kbit_per_s = " + format_value(c.kbit_per_s()) +
                           ": a cap needs a rate > 0");
        }
        r.cap.rate_bps = c.kbit_per_s() * 1e3;
        r.cap.bucket_bytes = c.bucket_bytes();
        r.cap.queue_s = c.queue_ms() > 0.0 ? c.queue_ms() / 1e3 : kDefaultQueueS;
        if (c.queue_ms() < 0.0) {
          fail(r.line, key + "cap.queue_ms = " + format_value(c.queue_ms()) + ": must be >= 0");
        }
        r.cap.shared = c.shared();
      }
      const bool does_something = r.cut || r.loss.kind != LossModel::Kind::kNone ||
                                  r.delay.delay_s != 0.0 || r.duplicate_p != 0.0 ||
                                  r.cap.rate_bps > 0.0;
      if (!does_something) {
        fail(r.line,
             key.substr(0, key.size() - 1) +
                 ": does nothing (give cut, loss, bursty_loss, delay_ms, duplicate or cap)");
      }
      out.rules.push_back(std::move(r));
    }
    return out;
  }

  std::string source_;
  const pb::Scenario& file_;
  const TextFormat::ParseInfoTree& tree_;
  std::map<std::string, std::vector<std::string>> sets_;
};

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& source) {
  pb::Scenario file;
  TextFormat::ParseInfoTree tree;
  try {
    parse_text_proto(text, source, file, &tree);
  } catch (const TextProtoError& e) {
    throw ConfigError(e.what());
  }
  return Reader(source, file, tree).read();
}

Scenario load_scenario(const std::string& path) {
  std::string text;
  try {
    text = read_text_file(path);
  } catch (const TextProtoError& e) {
    throw ConfigError(e.what());
  }
  return parse_scenario(text, path);
}

}  // namespace convoy::network
