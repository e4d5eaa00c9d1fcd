#include "core/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace placegrasp {

OutputFiles::~OutputFiles() {
  for (const auto& [temporary, target] : pending_) std::remove(temporary.c_str());
}

void OutputFiles::Add(const std::string& path, const FileWriter& write) {
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  try {
    write(temporary);
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
  pending_.emplace_back(temporary, path);
}

void OutputFiles::AddText(const std::string& path, const std::string& text) {
  Add(path, [&](const std::string& temporary) { WriteTextFile(temporary, text); });
}

void OutputFiles::Commit() {
  for (const auto& [temporary, target] : pending_) {
    std::error_code ec;
    std::filesystem::rename(temporary, target, ec);
    if (ec) throw std::runtime_error("could not write '" + target + "': " + ec.message());
  }
  pending_.clear();
}

void WriteTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + path + "' (missing folder or no access)");
  out << text;
  out.close();
  if (!out) throw std::runtime_error("could not write '" + path + "' (disk full?)");
}

}  // namespace placegrasp
