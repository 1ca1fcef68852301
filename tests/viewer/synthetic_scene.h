#pragma once
// The viewer tests' scene and pixel helpers.
#include <cstdlib>
#include <string>

#include "model/data/scene.h"
#include "renderer/canvas.h"
#include "renderer/image.h"

namespace modescope::test {

// Four pedestrians on straight lines for 30 steps: 1 and 2 approach head-on,
// 3 walks beside 1, 4 is 8 m away (outside the 4 m radius of everyone).
inline Scene SyntheticScene() {
  std::string text;
  for (int s = 0; s < 30; ++s) {
    const std::string f = std::to_string(s * 10) + " ";
    text += f + "1 " + std::to_string(0.4 * s) + " 5\n";
    text += f + "2 " + std::to_string(14 - 0.4 * s) + " 5.5\n";
    text += f + "3 " + std::to_string(0.4 * s) + " 6.2\n";
    text += f + "4 " + std::to_string(0.4 * s) + " 14\n";
  }
  return ParseScene(text, "synthetic.txt");
}

inline bool Near(const std::uint8_t* p, const Color& c, int tol = 12) {
  return std::abs(p[0] - c.r * 255) <= tol && std::abs(p[1] - c.g * 255) <= tol && std::abs(p[2] - c.b * 255) <= tol;
}

}  // namespace modescope::test
