#pragma once
// `train --nproc N` (and `bench train --nproc N`): N local ranks of this very program, each given the user's
// arguments plus its --rank and the run's store file; the one place processes start.
#include <string>
#include <vector>

namespace modescope {

// Runs `args` (argv without the program) as N ranks and waits for them. When one
// fails, the others get ten seconds to stop on their own (their collectives see
// the lost peer) and are then terminated. Ctrl-C reaches every rank, which stop
// together. Returns 0 when all succeed; else throws UserError naming the first
// rank that failed and how.
int LaunchLocalRanks(const std::vector<std::string>& args, int nproc);

}  // namespace modescope
