#include "base/digest.h"

#include <fstream>

#include <openssl/evp.h>

#include "base/user_error.h"

namespace modescope {

struct Sha256::Ctx {
  EVP_MD_CTX* md = nullptr;
};

Sha256::Sha256() : ctx_(std::make_unique<Ctx>()) {
  ctx_->md = EVP_MD_CTX_new();
  if (!ctx_->md || EVP_DigestInit_ex(ctx_->md, EVP_sha256(), nullptr) != 1) throw UserError("SHA-256: cannot initialise");
}

Sha256::~Sha256() { EVP_MD_CTX_free(ctx_->md); }

void Sha256::Update(const void* data, size_t size) {
  if (EVP_DigestUpdate(ctx_->md, data, size) != 1) throw UserError("SHA-256: update failed");
}

std::string Sha256::HexDigest() {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  if (EVP_DigestFinal_ex(ctx_->md, digest, &n) != 1) throw UserError("SHA-256: final failed");
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < n; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 15];
  }
  return out;
}

std::string ChecksumFiles(const std::vector<std::string>& files) {
  Sha256 h;
  for (const std::string& f : files) {
    std::ifstream in(f, std::ios::binary);
    CheckUser(static_cast<bool>(in), f + ": cannot open for reading");
    char buf[65536];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) h.Update(buf, static_cast<size_t>(in.gcount()));
  }
  return h.HexDigest();
}

}  // namespace modescope
