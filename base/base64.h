#pragma once
// Base64 (OpenSSL's libcrypto): binary data inside text files (SVG images, the inspector's data).
#include <cstddef>
#include <string>

namespace modescope {

std::string Base64(const void* data, size_t size);

}  // namespace modescope
