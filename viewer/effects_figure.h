#pragma once
// The figure of `effects`: each mode's mean final effect on the agent's forecast as an arrow in
// the agent's frame (heading up, the neighbour on its left), its 95 % intervals as an ellipse.
#include <string>

#include "analysis/mode_effects.h"
#include "renderer/canvas.h"

namespace modescope {

void DrawEffectsFigure(Canvas& canvas, const ModeEffects& effects, const std::string& title);

}  // namespace modescope
