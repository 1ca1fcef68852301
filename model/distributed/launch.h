#pragma once
// `train --nproc N` (and `bench train --nproc N`): N local ranks of this very program, each given the user's
// arguments plus its --rank and the run's store file; and one child process of a bench (a whole
// training, a pass on another numerical path, the browser measurement). The one place processes start:
// arguments go as argv, never through a shell.
#include <string>
#include <vector>

namespace modescope {

// Runs `args` (argv without the program) as N ranks and waits for them. When one
// fails, the others get ten seconds to stop on their own (their collectives see
// the lost peer) and are then terminated. Ctrl-C reaches every rank, which stop
// together. Returns 0 when all succeed; else throws UserError naming the first
// rank that failed and how.
int LaunchLocalRanks(const std::vector<std::string>& args, int nproc);

// Runs `exe` (a path) with `args` (argv without the program) and waits. With `output`, its stdout
// goes to that file (created or truncated; "/dev/null" drops it), and its stderr too unless
// `keep_stderr`; else both are this process's. Returns its exit status; a child killed by a signal
// is 128 + the signal, as a shell says. Throws UserError when it cannot start.
int RunProgram(const std::string& exe, const std::vector<std::string>& args, const std::string& output = "",
               bool keep_stderr = false);
// The same for this very program (/proc/self/exe).
int RunSelf(const std::vector<std::string>& args, const std::string& output = "", bool keep_stderr = false);

}  // namespace modescope
