#pragma once

#include <unistd.h>

#include <string>

namespace placegrasp {

/// This machine's host name ("unknown" when the system cannot say), for shard files and for
/// temporaries on storage that several machines share.
inline std::string HostName() {
  char name[256] = {};
  return ::gethostname(name, sizeof name - 1) == 0 ? name : "unknown";
}

}  // namespace placegrasp
