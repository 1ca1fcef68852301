#include "base/name_table.h"

namespace modescope {

std::string ListOfNames(const char* const* names, size_t count) {
  std::string s;
  for (size_t k = 0; k < count; ++k) s += std::string(k == 0 ? "" : k + 1 == count ? " or " : ", ") + names[k];
  return s;
}

}  // namespace modescope
