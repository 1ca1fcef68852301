#pragma once
// Ctrl-C (SIGINT) and SIGTERM during long commands (train, video): the signal
// only sets a flag, the work loop checks it and stops by throwing, so outputs in
// progress are removed and only complete files remain.
namespace modescope {

// Installs the handlers; a second signal kills the process the usual way.
void CatchInterrupts();

// True once SIGINT or SIGTERM has arrived since CatchInterrupts().
bool Interrupted();

}  // namespace modescope
