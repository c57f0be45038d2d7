#include "convoy/network/scenario.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "convoy/common/validation.h"

namespace convoy::network {

namespace {

bool contains(const std::vector<std::string>& hosts, const std::string& host) {
  return std::find(hosts.begin(), hosts.end(), host) != hosts.end();
}

// An empty list means every host but the sim server (and the unknown sender "").
bool in_set(const std::vector<std::string>& hosts, const std::string& host) {
  if (host == kSimServerHost) return false;
  return hosts.empty() ? true : contains(hosts, host);
}

std::string where(const Scenario& s, int line) {
  std::string out = s.source.empty() ? std::string("scenario") : s.source;
  if (line > 0) {
    out += ':';
    out += std::to_string(line);
  }
  return out + ": ";
}

void require_probability(const std::string& at, const std::string& key, double p) {
  require_in_range(at + key, p, 0.0, 1.0);
}

}  // namespace

double LossModel::mean_loss() const {
  switch (kind) {
    case Kind::kNone: return 0.0;
    case Kind::kBernoulli: return p;
    case Kind::kGilbertElliott: {
      const double sum = p_good_to_bad + p_bad_to_good;
      if (sum <= 0.0) return loss_good;  // never leaves the good state it starts in
      const double bad_share = p_good_to_bad / sum;
      return bad_share * loss_bad + (1.0 - bad_share) * loss_good;
    }
  }
  return 0.0;
}

bool LinkRule::covers(const std::string& sender, const std::string& receiver) const {
  if (sender == receiver) return false;
  if (in_set(from, sender) && in_set(to, receiver)) return true;
  return both_ways && in_set(from, receiver) && in_set(to, sender);
}

bool LinkRule::caps(const std::string& host) const {
  return cap.rate_bps > 0.0 && in_set(from, host);
}

bool Phase::active_at(double t_s) const {
  if (t_s < start_s) return false;
  if (period_s <= 0.0) return duration_s <= 0.0 || t_s < start_s + duration_s;
  const double k = std::floor((t_s - start_s) / period_s);
  const double begin = start_s + k * period_s;
  if (until_s > 0.0 && begin >= until_s) return false;
  return duration_s <= 0.0 || t_s < begin + duration_s;
}

double Phase::activation_start(double t_s) const {
  if (period_s <= 0.0 || t_s < start_s) return start_s;
  return start_s + std::floor((t_s - start_s) / period_s) * period_s;
}

std::vector<std::string> Scenario::hosts() const {
  std::set<std::string> all;
  for (const Phase& p : phases) {
    for (const LinkRule& r : p.rules) {
      all.insert(r.from.begin(), r.from.end());
      all.insert(r.to.begin(), r.to.end());
    }
  }
  return {all.begin(), all.end()};
}

void Scenario::validate() const {
  for (std::size_t i = 0; i < phases.size(); ++i) {
    const Phase& p = phases[i];
    const std::string at = where(*this, p.line) + "phase[" + std::to_string(i) + "].";
    require_non_negative(at + "at_s", p.start_s);
    require_non_negative(at + "for_s", p.duration_s);
    require_non_negative(at + "every_s", p.period_s);
    require_non_negative(at + "until_s", p.until_s);
    if (p.period_s > 0.0 && (p.duration_s <= 0.0 || p.duration_s >= p.period_s)) {
      fail_config(
          at + "for_s", p.duration_s,
          "a repeating phase must last > 0 and less than every_s = " + format_value(p.period_s));
    }
    if (p.until_s > 0.0 && p.until_s <= p.start_s) {
      fail_config(at + "until_s", p.until_s, "must be > at_s = " + format_value(p.start_s));
    }
    if (p.until_s > 0.0 && p.period_s <= 0.0) {
      fail_config(at + "until_s", p.until_s, "needs every_s (a phase that repeats)");
    }
    for (std::size_t j = 0; j < p.rules.size(); ++j) {
      const LinkRule& r = p.rules[j];
      const std::string rat = where(*this, r.line > 0 ? r.line : p.line) + "phase[" +
                              std::to_string(i) + "].link[" + std::to_string(j) + "].";
      for (const auto* list : {&r.from, &r.to}) {
        for (const std::string& h : *list) {
          if (h == kSimServerHost) {
            throw ConfigError(rat + (list == &r.from ? "from" : "to") + " = \"" + h +
                              "\": the sim server's clock is never degraded");
          }
        }
      }
      require_probability(rat, "duplicate", r.duplicate_p);
      const LossModel& l = r.loss;
      if (l.kind == LossModel::Kind::kBernoulli) require_probability(rat, "loss", l.p);
      if (l.kind == LossModel::Kind::kGilbertElliott) {
        require_probability(rat, "bursty_loss.p_good_to_bad", l.p_good_to_bad);
        require_probability(rat, "bursty_loss.p_bad_to_good", l.p_bad_to_good);
        require_probability(rat, "bursty_loss.loss_good", l.loss_good);
        require_probability(rat, "bursty_loss.loss_bad", l.loss_bad);
        if (l.p_bad_to_good <= 0.0) {
          fail_config(rat + "bursty_loss.p_bad_to_good", l.p_bad_to_good,
                      "must be > 0 (a bad state that never ends is a cut: use cut: true)");
        }
      }
      require_non_negative(rat + "delay_ms", r.delay.delay_s * 1e3);
      require_non_negative(rat + "jitter_ms", r.delay.jitter_s * 1e3);
      if (r.delay.jitter_s > r.delay.delay_s) {
        fail_config(rat + "jitter_ms", r.delay.jitter_s * 1e3,
                    "must be <= delay_ms = " + format_value(r.delay.delay_s * 1e3));
      }
      if (r.delay.reorder && r.delay.jitter_s <= 0.0) {
        throw ConfigError(rat + "reorder = true: needs jitter_ms > 0 to reorder anything");
      }
      const RateCap& c = r.cap;
      require_non_negative(rat + "cap.kbit_per_s", c.rate_bps / 1e3);
      require_non_negative(rat + "cap.bucket_bytes", c.bucket_bytes);
      require_non_negative(rat + "cap.queue_ms", c.queue_s * 1e3);
      if (c.rate_bps > 0.0 && !r.to.empty()) {
        throw ConfigError(rat +
                          "to: a cap limits what its `from` hosts send to anyone; "
                          "give it in a link rule of its own without `to`");
      }
      if (c.shared && r.from.empty()) {
        throw ConfigError(rat +
                          "cap.shared = true: name the hosts that share the channel in "
                          "`from`");
      }
    }
  }
}

}  // namespace convoy::network
