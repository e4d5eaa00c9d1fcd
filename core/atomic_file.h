#pragma once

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

  /// @throws whatever `write` throws (the temporary is removed).
  void Add(const std::string& path, const FileWriter& write);
  void AddText(const std::string& path, const std::string& text);
  /// @throws std::runtime_error when a rename fails.
  void Commit();

 private:
  std::vector<std::pair<std::string, std::string>> pending_;  // (temporary, target)
};

/// Writes `text` to `path` as an error-checked stream. @throws std::runtime_error.
void WriteTextFile(const std::string& path, const std::string& text);

}  // namespace placegrasp
