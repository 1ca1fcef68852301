#pragma once
// A handle on one of a network's own parameters by name (its storage, its gradient), for tests that set
// or nudge a weight: named_parameters() is a copy of the handles, so the handle is returned by value.
#include <catch2/catch.hpp>
#include <string>

#include "model/internal/mode_network.h"

namespace modescope::test {

inline torch::Tensor Parameter(internal::ModeNetwork& net, const std::string& name) {
  for (const auto& p : net->named_parameters())
    if (p.key() == name) return p.value();
  FAIL("no parameter " << name);
  return {};
}

}  // namespace modescope::test
