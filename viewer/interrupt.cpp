#include "viewer/interrupt.h"

#include <csignal>

namespace modescope {
namespace {

// A signal handler can only touch a lock-free flag of static storage.
volatile std::sig_atomic_t interrupted = 0;

void OnSignal(int signal) {
  interrupted = 1;
  std::signal(signal, SIG_DFL);  // the next one ends the process
}

}  // namespace

void CatchInterrupts() {
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
}

bool Interrupted() { return interrupted != 0; }

}  // namespace modescope
