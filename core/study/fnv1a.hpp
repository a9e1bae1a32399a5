// FNV-1a, 64 bits: a hash of text that is the same on every machine, compiler and build, for
// a sweep's identity and the stream of each sampled key's draws. It tells accidents apart
// (another seed, another grid, another key), not forgeries: it is not cryptographic.
#pragma once

#include <cstdint>
#include <string_view>

namespace smarm {

/// FNV-1a's offset basis: the hash of no text.
inline constexpr std::uint64_t kFnv1aBasis = 0xcbf29ce484222325ULL;

/// The FNV-1a 64-bit hash of `text`, continuing from `h` (a hash of earlier text).
constexpr std::uint64_t fnv1a64(std::string_view text, std::uint64_t h = kFnv1aBasis) {
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;  // the FNV 64-bit prime
  }
  return h;
}

}  // namespace smarm
