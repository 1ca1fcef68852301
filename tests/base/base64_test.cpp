// Base64 against RFC 4648's test vectors.
#include "base/base64.h"

#include <catch2/catch.hpp>
#include <string>

using namespace modescope;

TEST_CASE("Base64: RFC 4648 vectors, and bytes past 127", "[base]") {
  auto b = [](const std::string& s) { return Base64(s.data(), s.size()); };
  CHECK(b("") == "");
  CHECK(b("f") == "Zg==");
  CHECK(b("fo") == "Zm8=");
  CHECK(b("foo") == "Zm9v");
  CHECK(b("foob") == "Zm9vYg==");
  CHECK(b("fooba") == "Zm9vYmE=");
  CHECK(b("foobar") == "Zm9vYmFy");
  const unsigned char bytes[] = {0xff, 0x00, 0xfe};
  CHECK(Base64(bytes, 3) == "/wD+");
}
