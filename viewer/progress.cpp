#include "viewer/progress.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace modescope {

bool ShowsProgress(int done, int total) {
  if (total <= 12 || done >= total) return true;
  // The first item whose share reaches q quarters: ceil(q * total / 4).
  for (int q = 1; q <= 4; ++q)
    if (done == (q * total + 3) / 4) return true;
  return false;
}

void ProgressBar(const char* what, int done, int total) {
  if (!isatty(fileno(stderr))) {
    if (ShowsProgress(done, total)) std::fprintf(stderr, "%s %d/%d\n", what, done, total);
    return;
  }
  const int width = 30, filled = total > 0 ? width * done / total : width;
  std::fprintf(stderr, "\r%s [%s%s] %d/%d", what, std::string(filled, '#').c_str(), std::string(width - filled, ' ').c_str(),
               done, total);
  if (done == total) std::fprintf(stderr, "\n");
}


}  // namespace modescope
