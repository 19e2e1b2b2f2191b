#include "tools/common/stop_signal.h"

#include <csignal>

namespace shipsim::tools {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void OnStopSignal(int) { g_stop.store(true); }

}  // namespace

void InstallStopHandlers(std::initializer_list<int> extra, bool restart) {
  struct sigaction sa{};
  sa.sa_handler = OnStopSignal;
  sa.sa_flags = restart ? SA_RESTART : 0;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  for (int s : extra) sigaction(s, &sa, nullptr);
}

std::atomic<bool>& StopFlag() { return g_stop; }

}  // namespace shipsim::tools
