// What a signal does to smarm: Ctrl-C, kill, a closed terminal or pipe remove the temporaries
// of the files being written (core/base/file_io.hpp), then the process dies of the signal;
// while a sweep runs, Ctrl-C asks its runs to stop instead, so it keeps the rows finished.
#pragma once

#include <atomic>

namespace smarm::cli {

/// Installs the handlers that remove the temporaries and die (SIGINT, SIGTERM, SIGHUP,
/// SIGQUIT, SIGPIPE: core/base/file_io.hpp's remove_temporaries_on_signals); the first thing
/// main() does. A signal smarm was started ignoring (nohup) stays ignored.
void clean_up_on_signals();

/// The flag runs check between solver calls (Simulator::set_stop_flag).
std::atomic<bool>& stop_flag();

/// From now on, Ctrl-C raises stop_flag() instead of ending the process.
void stop_on_interrupt();
/// Ctrl-C does again what it did before stop_on_interrupt() (removes the temporaries and dies).
void die_on_interrupt();

/// From now on, Ctrl-C, SIGTERM and SIGHUP raise stop_flag() instead of ending the process:
/// a run on a rig sends S and keeps its log whichever ends it (not undone: the command ends
/// the process after).
void stop_on_termination();

}  // namespace smarm::cli
