#pragma once
// The paper's Fig. 6 chosen by the data instead of by hand: for each mode, the
// edges the model is most sure of, spread over distinct scenes and times.
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/mode_table.h"

namespace modescope {

struct GalleryEdge {
  ModeRow row;
  double confidence = 0;  // the probability of the edge's (argmax) mode
};

struct GalleryOptions {
  int per_mode = 12;       // edges per mode
  int min_gap_steps = 25;  // two edges of one scene at least this many steps apart (10 s at 0.4 s)
  uint64_t seed = 1;       // order among equally confident edges (many round to p = 1 in float)
  void Check() const;      // throws UserError naming --per-mode / --min-gap
};

// Keeps, per mode, the most confident candidates in descending confidence
// (ties in a seeded random order, so that they do not all come from the scene's start), skipping any within min_gap_steps of an
// edge already kept for that mode in the same scene. Returns [mode][rank].
std::vector<std::vector<GalleryEdge>> SelectGallery(std::vector<GalleryEdge> candidates, int modes,
                                                    const GalleryOptions& o);

}  // namespace modescope
