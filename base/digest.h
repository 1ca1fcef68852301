#pragma once
// SHA-256 (OpenSSL's libcrypto) for checkpoint payloads and training-file
// checksums: a damaged or altered file must not load as if it were fine.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace modescope {

class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void Update(const void* data, size_t size);
  void Update(const std::string& text) { Update(text.data(), text.size()); }
  // The digest as 64 lower-case hex digits; the object is spent afterwards.
  std::string HexDigest();

 private:
  struct Ctx;
  std::unique_ptr<Ctx> ctx_;
};

// SHA-256 of the bytes of the files, in order, as 64 hex digits; UserError for a file that cannot be read.
std::string ChecksumFiles(const std::vector<std::string>& files);

}  // namespace modescope
