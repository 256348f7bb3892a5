// FFmpeg's libavutil (already linked for the video encoder) supplies the SHA-256.
#include "file_hash.h"

extern "C" {
#include <libavutil/mem.h>
#include <libavutil/sha.h>
}

#include <array>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <vector>

#include "autoscan/core/errors.h"

namespace autoscan::trial {

namespace {

using Sha = std::unique_ptr<AVSHA, void (*)(void*)>;

Sha NewSha256() {
  Sha sha(av_sha_alloc(), av_free);
  if (!sha || av_sha_init(sha.get(), 256) < 0) throw core::Error("SHA-256: out of memory");
  return sha;
}

std::string HexDigest(AVSHA* sha) {
  std::array<std::uint8_t, 32> digest{};
  av_sha_final(sha, digest.data());
  std::string hex;
  char byte[3];
  for (const std::uint8_t b : digest) {
    std::snprintf(byte, sizeof byte, "%02x", b);
    hex += byte;
  }
  return hex;
}

}  // namespace

std::string FileSha256(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(path + ": cannot be read to take its hash");
  const Sha sha = NewSha256();
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    if (n > 0) av_sha_update(sha.get(), reinterpret_cast<const std::uint8_t*>(buffer.data()), n);
  }
  return HexDigest(sha.get());
}

std::string TextSha256(const std::string& text) {
  const Sha sha = NewSha256();
  av_sha_update(sha.get(), reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  return HexDigest(sha.get());
}

}  // namespace autoscan::trial
