#pragma once
// Which progress lines a long command prints to a log (not a terminal): every item of a short
// run, else the first item at or past each quarter, so the lines are evenly spaced.
namespace modescope {

// Whether item `done` of `total` (1-based) gets a line.
bool ShowsProgress(int done, int total);

// A progress bar on a terminal; on a log, ShowsProgress's lines ("video 12/40").
void ProgressBar(const char* what, int done, int total);

}  // namespace modescope
