#include "base/base64.h"

#include <openssl/evp.h>

namespace modescope {

std::string Base64(const void* data, size_t size) {
  std::string out(4 * ((size + 2) / 3) + 1, '\0');
  const int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(out.data()), static_cast<const unsigned char*>(data),
                                static_cast<int>(size));
  out.resize(n);
  return out;
}

}  // namespace modescope
