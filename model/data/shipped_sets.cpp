#include "model/data/shipped_sets.h"

#include <algorithm>

namespace modescope {

bool IsShippedSet(const std::string& name) {
  const auto& sets = ShippedSets();
  return std::find(sets.begin(), sets.end(), name) != sets.end();
}

std::string ShippedSetsText() {
  const auto& sets = ShippedSets();
  std::string text;
  for (size_t i = 0; i < sets.size(); ++i) text += (i == 0 ? "" : i + 1 == sets.size() ? " or " : ", ") + sets[i];
  return text;
}

}  // namespace modescope
