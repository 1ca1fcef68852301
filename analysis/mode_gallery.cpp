#include "analysis/mode_gallery.h"

#include <algorithm>
#include <cstdlib>
#include <random>

#include "base/user_error.h"

namespace modescope {

void GalleryOptions::Check() const {
  CheckUser(per_mode >= 1 && per_mode <= 100, "--per-mode: expected 1 to 100 edges per mode");
  CheckUser(min_gap_steps >= 0, "--min-gap: expected 0 or more steps");
}

std::vector<std::vector<GalleryEdge>> SelectGallery(std::vector<GalleryEdge> candidates, int modes,
                                                    const GalleryOptions& o) {
  o.Check();
  std::mt19937_64 rng(o.seed);
  std::shuffle(candidates.begin(), candidates.end(), rng);
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const GalleryEdge& a, const GalleryEdge& b) { return a.confidence > b.confidence; });
  std::vector<std::vector<GalleryEdge>> kept(modes);
  for (const GalleryEdge& c : candidates) {
    const int m = c.row.mode;
    if (m < 0 || m >= modes || static_cast<int>(kept[m].size()) >= o.per_mode) continue;
    const bool crowded = std::any_of(kept[m].begin(), kept[m].end(), [&](const GalleryEdge& k) {
      return k.row.scene == c.row.scene && std::abs(k.row.step - c.row.step) < o.min_gap_steps;
    });
    if (!crowded) kept[m].push_back(c);
  }
  return kept;
}

}  // namespace modescope
