#pragma once

#include <functional>
#include <string>
#include <vector>

namespace placegrasp {

/// One command to run as its own process, its stdout and stderr going to `log_path`.
struct ProcessJob {
  std::string name;
  std::vector<std::string> argv;  ///< argv[0] is the executable's path
  std::string log_path;
};

/// How a job ended: `failure` is empty when it exited with status 0, else says how it ended
/// ("exit status 1", "killed by signal 9").
struct ProcessOutcome {
  std::string name, failure;
};

/// Runs every job, at most `parallel` at a time, and calls `on_done` (in this thread) as each
/// ends. A child dies with this process (it gets SIGTERM when the parent goes), so an
/// interrupted run leaves no process behind. @throws std::runtime_error when a process cannot be
/// started.
void RunProcesses(const std::vector<ProcessJob>& jobs, int parallel,
                  const std::function<void(const ProcessOutcome&)>& on_done);

}  // namespace placegrasp
