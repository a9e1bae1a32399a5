// What a signal does to smarm: Ctrl-C, kill, a closed terminal or pipe remove the temporaries
// of the files being written (core/base/file_io.hpp), then the process dies of the signal;
// while a sweep runs, Ctrl-C asks its runs to stop instead, so it keeps the rows finished.
#pragma once

#include <atomic>

namespace smarm::cli {

/// Installs the handlers that remove the temporaries and die (SIGINT, SIGTERM, SIGHUP,
/// SIGQUIT, SIGPIPE); the first thing main() does.
void clean_up_on_signals();

/// The flag runs check between solver calls (Simulator::set_stop_flag).
std::atomic<bool>& stop_flag();

/// From now on, Ctrl-C raises stop_flag() instead of ending the process.
void stop_on_interrupt();
/// Ctrl-C removes the temporaries and dies again, as clean_up_on_signals() set it.
void die_on_interrupt();

}  // namespace smarm::cli
