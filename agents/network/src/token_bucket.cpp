#include "convoy/network/token_bucket.h"

#include <algorithm>

namespace convoy::network {

TokenBucket::TokenBucket(double rate_bytes_per_s, double bucket_bytes, double queue_s)
    : rate_(rate_bytes_per_s), bucket_(bucket_bytes), queue_s_(queue_s), tokens_(bucket_bytes) {}

std::optional<double> TokenBucket::admit(double now_s, double bytes) {
  if (!started_) {
    started_ = true;
    last_s_ = now_s;
  }
  now_s = std::max(now_s, last_s_);
  tokens_ = std::min(bucket_, tokens_ + rate_ * (now_s - last_s_));
  last_s_ = now_s;
  const double left = tokens_ - bytes;
  if (left >= 0.0) {
    tokens_ = left;
    return now_s;
  }
  const double wait_s = -left / rate_;
  if (wait_s > queue_s_) return std::nullopt;
  tokens_ = left;
  return now_s + wait_s;
}

}  // namespace convoy::network
