#include "slamnav/common/StopRequest.h"

#include <csignal>
#include <cstdlib>
#include <unistd.h>

namespace slamnav::common {
namespace {
volatile std::sig_atomic_t g_stop = 0;

extern "C" void onSignal(int sig) {
  if (g_stop) {
    std::_Exit(128 + sig);
  }
  g_stop = 1;
  const char msg[] = "\nslamnav: stop requested, finishing and writing outputs (again to abort)\n";
  [[maybe_unused]] auto n = ::write(2, msg, sizeof msg - 1);
}
}  // namespace

void installStopHandler() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool stopRequested() { return g_stop != 0; }
void requestStop() { g_stop = 1; }

}  // namespace slamnav::common
