// Work shared among threads: the sweep's rows and --verify's perturbed runs.
#pragma once

#include <system_error>
#include <thread>
#include <vector>

namespace smarm {

/// Runs `worker` on up to `threads` threads, this one included, and returns when every one
/// has returned. Each worker takes its tasks from a shared counter until none is left, so
/// where the system gives fewer threads than asked the ones running share the work.
template <class Worker>
void run_on_threads(int threads, Worker&& worker) {
  std::vector<std::thread> pool;
  for (int j = 1; j < threads; ++j) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // the system gives no more threads: the ones running share the work
    }
  }
  worker();
  for (auto& t : pool) t.join();
}

}  // namespace smarm
