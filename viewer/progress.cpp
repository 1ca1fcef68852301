#include "viewer/progress.h"

namespace modescope {

bool ShowsProgress(int done, int total) {
  if (total <= 12 || done >= total) return true;
  // The first item whose share reaches q quarters: ceil(q * total / 4).
  for (int q = 1; q <= 4; ++q)
    if (done == (q * total + 3) / 4) return true;
  return false;
}

}  // namespace modescope
