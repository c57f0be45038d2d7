#pragma once
// FNV-1a, 64 bit: a fast, stable hash of bytes for seeds, fingerprints and checksums that
// must come out the same on every machine and run (std::hash promises neither).

#include <cstdint>
#include <string_view>

namespace convoy {

inline constexpr std::uint64_t kFnv1aBasis = 0xcbf29ce484222325ULL;

/// The FNV-1a hash of `bytes`, continuing from `h` (chain calls to hash several parts).
constexpr std::uint64_t fnv1a_64(std::string_view bytes, std::uint64_t h = kFnv1aBasis) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace convoy
