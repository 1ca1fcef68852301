#pragma once
// The five leave-one-out sets of ETH/UCY the project ships (assets/data/eth_ucy/SET/{train,val,test}),
// in the paper's Table 1 order: one list for every command, the Python module and the tests.
#include <string>
#include <vector>

namespace modescope {

inline const std::vector<std::string>& ShippedSets() {
  static const std::vector<std::string> sets = {"eth", "hotel", "univ", "zara1", "zara2"};
  return sets;
}

// Whether `name` is one of them.
bool IsShippedSet(const std::string& name);

// "eth, hotel, univ, zara1 or zara2", for messages.
std::string ShippedSetsText();

}  // namespace modescope
