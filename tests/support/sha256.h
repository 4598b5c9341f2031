// SHA-256 (FIPS 180-4) for golden-output hashes; hex digest of a byte range or of a plane's
// rows (strides excluded, so a hash names the pixels, not the layout).
#ifndef RVK_TESTS_SUPPORT_SHA256_H
#define RVK_TESTS_SUPPORT_SHA256_H

#include <cstddef>
#include <cstdint>
#include <string>

namespace rvk_test {

class Sha256 {
 public:
  Sha256();
  void update(const void* data, size_t n);
  std::string hex_digest();  // finishes the hash

 private:
  void block(const uint8_t* p);
  uint32_t h_[8];
  uint8_t buf_[64];
  size_t buf_len_ = 0;
  uint64_t total_ = 0;
};

std::string sha256_hex(const void* data, size_t n);
std::string sha256_plane(const uint8_t* data, int64_t stride, size_t row_bytes, int height);

}  // namespace rvk_test

#endif
