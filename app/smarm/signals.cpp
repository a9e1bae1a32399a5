#include "app/smarm/signals.hpp"

#include <signal.h>

#include "core/base/file_io.hpp"

namespace smarm::cli {
namespace {

std::atomic<bool> g_stop{false};
struct sigaction g_before_stop {};  ///< SIGINT's action before stop_on_interrupt().

extern "C" void on_interrupt(int) { g_stop.store(true); }

}  // namespace

void clean_up_on_signals() { remove_temporaries_on_signals(); }

std::atomic<bool>& stop_flag() { return g_stop; }

void stop_on_interrupt() {
  struct sigaction now {};
  // An ignored Ctrl-C (a script's background job) stays ignored.
  if (sigaction(SIGINT, nullptr, &now) != 0 || now.sa_handler == SIG_IGN) return;
  g_before_stop = now;
  struct sigaction stop {};
  stop.sa_handler = on_interrupt;
  sigemptyset(&stop.sa_mask);
  sigaction(SIGINT, &stop, nullptr);
}

void die_on_interrupt() {
  struct sigaction now {};
  if (sigaction(SIGINT, nullptr, &now) == 0 && now.sa_handler == on_interrupt)
    sigaction(SIGINT, &g_before_stop, nullptr);
}

void stop_on_termination() {
  stop_on_interrupt();
  for (const int sig : {SIGTERM, SIGHUP}) {
    struct sigaction now {};
    if (sigaction(sig, nullptr, &now) != 0 || now.sa_handler == SIG_IGN) continue;
    struct sigaction stop {};
    stop.sa_handler = on_interrupt;
    sigemptyset(&stop.sa_mask);
    sigaction(sig, &stop, nullptr);
  }
}

}  // namespace smarm::cli
