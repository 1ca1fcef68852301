#pragma once
// One mode order for every model (docs/MODEL.md, "Mode order"): the paper's
// convention read off the scenario table of a split. The last mode is the one
// most concentrated in scenario A (close, head-on), the one before it, of the
// rest, the most concentrated in B (close, same direction); the others keep
// the order of their share of all edges, largest first. "Concentrated" is the
// lift P(mode | scenario) / P(mode). For G = 3 that is the paper's mode 3 = A,
// mode 2 = B, mode 1 = the most even.
#include <array>
#include <vector>

namespace modescope {

// scenario[m][s]: edges of reported mode m in scenario s (A, B, C, D, none).
// Returns new_to_old: the new mode k is the reported mode new_to_old[k].
std::vector<int> CanonicalModeOrder(const std::vector<std::array<long, 5>>& scenario);

// Composes a checkpoint's stored order (network mode of each reported mode;
// empty: identity) with a reordering of its reported modes.
std::vector<int> ComposeModeOrder(const std::vector<int>& stored, const std::vector<int>& new_to_old);

}  // namespace modescope
