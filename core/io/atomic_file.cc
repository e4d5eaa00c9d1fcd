#include "core/io/atomic_file.h"

#include <pthread.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/util/host_name.h"

namespace placegrasp {
namespace {

// The temporaries a signal handler must remove: fixed slots, since a handler can neither lock nor
// allocate. A slot is free (0), being filled (1) or holds a path (2).
constexpr int kSlots = 256;
constexpr size_t kPathBytes = 4096;
struct Slot {
  std::atomic<int> state{0};
  char path[kPathBytes];
};
Slot slots[kSlots];

int Register(const std::string& path) {
  if (path.size() >= kPathBytes) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (slots[i].state.compare_exchange_strong(expected, 1)) {
      std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
      slots[i].state.store(2);
      return i;
    }
  }
  return -1;  // more than kSlots pending files: the destructor still removes them on errors
}

void Unregister(int slot) {
  if (slot >= 0) slots[slot].state.store(0);
}

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

void OnSignal(int signal) {
  RemovePendingTemporaries();
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

// Holds the signals above for its lifetime.
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t held;
    sigemptyset(&held);
    for (int s : kSignals) sigaddset(&held, s);
    pthread_sigmask(SIG_BLOCK, &held, &previous_);
  }
  ~SignalsHeld() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

 private:
  sigset_t previous_;
};

namespace fs = std::filesystem;

// The same file however spelled: one existing file, or two spellings of one path.
bool SameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::equivalent(a, b, ec)) return true;
  const fs::path canonical_a = fs::weakly_canonical(fs::absolute(a), ec);
  if (ec) return false;
  const fs::path canonical_b = fs::weakly_canonical(fs::absolute(b), ec);
  return !ec && canonical_a == canonical_b;
}

void CheckNotNamedTwice(const std::string& path, const std::vector<std::string>& earlier) {
  for (const std::string& e : earlier) {
    if (!e.empty() && SameFile(e, path)) {
      throw std::invalid_argument("'" + path +
                                  "' is named for two outputs; give each output its own file");
    }
  }
}

void CheckTarget(const std::string& path) {
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec)) {
    throw std::invalid_argument("output '" + path +
                                "' exists and is not a regular file (a folder or a device); name "
                                "a file to write");
  }
  const fs::path folder = fs::path(path).parent_path();
  if (!folder.empty() && !fs::is_directory(folder, ec)) {
    throw std::invalid_argument("cannot write '" + path + "': its folder '" + folder.string() +
                                "' does not exist; create it or name another");
  }
}

}  // namespace

void CheckOutputPaths(const std::vector<std::string>& inputs,
                      const std::vector<std::string>& outputs) {
  for (size_t i = 0; i < outputs.size(); ++i) {
    const std::string& out = outputs[i];
    if (out.empty()) continue;
    for (const std::string& in : inputs) {
      if (!in.empty() && SameFile(in, out)) {
        throw std::invalid_argument("output '" + out + "' is the input '" + in +
                                    "'; writing it would replace the input, so name another file");
      }
    }
    CheckNotNamedTwice(out, {outputs.begin(), outputs.begin() + i});
    CheckTarget(out);
  }
}

void CheckOutputFolder(const std::string& dir, const std::string& flag) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw std::invalid_argument(flag + " '" + dir +
                                "' exists and is not a folder; name a folder (it is created "
                                "when missing)");
  }
}

void RemovePendingTemporaries() {
  for (Slot& slot : slots) {
    if (slot.state.load() == 2) ::unlink(slot.path);
  }
}

void RemoveTemporariesOnSignals() {
  for (int s : kSignals) std::signal(s, OnSignal);
}

OutputFiles::~OutputFiles() {
  for (const Pending& p : pending_) {
    std::remove(p.temporary.c_str());
    Unregister(p.slot);
  }
}

void OutputFiles::Add(const std::string& path, const FileWriter& write) {
  std::vector<std::string> targets;
  for (const Pending& p : pending_) targets.push_back(p.target);
  CheckNotNamedTwice(path, targets);
  CheckTarget(path);
  // The host too: processes on two machines writing to shared storage may share a PID.
  const std::string temporary = path + ".tmp." + HostName() + "." + std::to_string(::getpid());
  const int slot = Register(temporary);  // before the first byte, so a signal removes it
  try {
    write(temporary);
  } catch (...) {
    std::remove(temporary.c_str());
    Unregister(slot);
    throw;
  }
  pending_.push_back({temporary, path, slot});
}

void OutputFiles::AddText(const std::string& path, const std::string& text) {
  Add(path, [&](const std::string& temporary) { WriteTextFile(temporary, text); });
}

void OutputFiles::Commit() {
  const SignalsHeld held;  // a signal now is handled after the last rename
  for (const Pending& p : pending_) {
    std::error_code ec;
    std::filesystem::rename(p.temporary, p.target, ec);
    if (ec) throw std::runtime_error("could not write '" + p.target + "': " + ec.message());
  }
  for (const Pending& p : pending_) Unregister(p.slot);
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
