#include "app/smarm/signals.hpp"

#include <csignal>

#include "core/base/file_io.hpp"

namespace smarm::cli {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void remove_temporaries_and_die(int sig) {
  remove_temporaries_now();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

extern "C" void on_interrupt(int) { g_stop.store(true); }

}  // namespace

void clean_up_on_signals() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE}) {
    std::signal(sig, remove_temporaries_and_die);
  }
}

std::atomic<bool>& stop_flag() { return g_stop; }

void stop_on_interrupt() { std::signal(SIGINT, on_interrupt); }

void die_on_interrupt() { std::signal(SIGINT, remove_temporaries_and_die); }

}  // namespace smarm::cli
