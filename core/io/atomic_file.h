#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace placegrasp {

/// Writes one file given its path.
using FileWriter = std::function<void(const std::string& path)>;

/// A set of output files that appear together or not at all (DESIGN §6: nothing is
/// half-written). Add() writes each to a temporary beside its target; Commit() renames them all.
/// Without Commit() (an exception, Ctrl-C unwinding) the destructor removes the temporaries.
class OutputFiles {
 public:
  OutputFiles() = default;
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  ~OutputFiles();

  /// @throws std::invalid_argument, before writing, for a path already in the set or one that
  /// CheckOutputPaths refuses; whatever `write` throws (the temporary is removed).
  void Add(const std::string& path, const FileWriter& write);
  void AddText(const std::string& path, const std::string& text);
  /// @throws std::runtime_error when a rename fails.
  void Commit();

 private:
  struct Pending {
    std::string temporary, target;
    int slot;  ///< its entry in the signal handler's list, or −1 when that list was full
  };
  std::vector<Pending> pending_;
};

/// Refuses, before a command does its work, an output that would replace one of its `inputs` or
/// another output, that exists as something other than a file (a folder, a device), or whose
/// folder does not exist. Empty paths (outputs not asked for) are skipped.
/// @throws std::invalid_argument naming the path and what to do.
void CheckOutputPaths(const std::vector<std::string>& inputs,
                      const std::vector<std::string>& outputs);

/// Refuses an output folder `dir` (given as `flag`) that exists as something other than a
/// folder. @throws std::invalid_argument.
void CheckOutputFolder(const std::string& dir, const std::string& flag);

/// Makes SIGINT, SIGTERM and SIGHUP (Ctrl-C, kill, a closed terminal) remove the temporaries of
/// every OutputFiles still pending, then end the process by that signal (exit status 128 + n),
/// so an interrupted command leaves no output and no temporary behind. Commit() holds these
/// signals while it renames, so a set of outputs is never half renamed. Call once, from main.
void RemoveTemporariesOnSignals();

/// Removes every pending temporary now, as the signal handler does (async-signal-safe).
void RemovePendingTemporaries();

/// Writes `text` to `path` as an error-checked stream. @throws std::runtime_error.
void WriteTextFile(const std::string& path, const std::string& text);

}  // namespace placegrasp
