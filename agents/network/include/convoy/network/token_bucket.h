#pragma once
// A token-bucket shaper (pure): packets leave in order, at most `bucket_bytes` at once and then
// at `rate_bytes_per_s`; a packet that would wait longer than `queue_s` for its tokens is
// dropped and takes none (a tbf qdisc's queue limit, in time).

#include <optional>

namespace convoy::network {

class TokenBucket {
 public:
  /// rate_bytes_per_s > 0, bucket_bytes > 0, queue_s >= 0. The bucket starts full.
  TokenBucket(double rate_bytes_per_s, double bucket_bytes, double queue_s);
  /// The time (>= now_s) at which a packet of `bytes` offered at now_s leaves, or nothing if
  /// it is dropped. now_s must not go backwards (an earlier time is taken as the last one).
  std::optional<double> admit(double now_s, double bytes);

 private:
  double rate_;
  double bucket_;
  double queue_s_;
  double tokens_;  ///< may go negative: bytes promised to packets still waiting
  double last_s_ = 0.0;
  bool started_ = false;
};

}  // namespace convoy::network
