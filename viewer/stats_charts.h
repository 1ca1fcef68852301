#pragma once
// The charts of `modescope stats`, drawn by the renderer.
#include <string>

#include "analysis/mode_stats.h"

namespace modescope {

// Writes scenario_modes.png (paper Fig. 5: the mode distribution within each
// scenario), shifts.png (Fig. 7: what changes per transition type) and
// timeline.png (each mode's share over the scene) into `dir`; `format` png, svg or pdf.
// UserError naming --format unless it is png, svg or pdf (checked before the statistics are computed).
void CheckChartFormat(const std::string& format);

void WriteStatsCharts(const ModeStats& stats, const std::string& dir, const std::string& format = "png");

}  // namespace modescope
