#include "experiments/config_reading.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <stdexcept>

namespace placegrasp {

void FailAt(const std::string& path, const YAML::Node& node, const std::string& key,
            const std::string& what) {
  const int line = node.IsDefined() ? node.Mark().line + 1 : 0;
  throw std::invalid_argument(path + ":" + (line > 0 ? std::to_string(line) : "?") + ": " + key +
                              ": " + what);
}

void CheckKnownKeys(const std::string& path, const YAML::Node& root,
                    const std::vector<std::string>& known) {
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      FailAt(path, entry.first, key, "unknown key");
    }
  }
}

double ReadPositive(const std::string& path, const YAML::Node& node, const std::string& key) {
  double value = 0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    FailAt(path, node, key, "needs a number");
  }
  if (!(value > 0) || !std::isfinite(value)) FailAt(path, node, key, "must be positive");
  return value;
}

long ReadInteger(const std::string& path, const YAML::Node& node, const std::string& key,
                 long lower, long upper) {
  long value = 0;
  try {
    value = node.as<long>();
  } catch (const YAML::Exception&) {
    FailAt(path, node, key, "needs a whole number");
  }
  if (value < lower || value > upper) {
    FailAt(path, node, key,
           "must be from " + std::to_string(lower) + " to " + std::to_string(upper));
  }
  return value;
}

std::string UtcNow() {
  const std::time_t t = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return text;
}

}  // namespace placegrasp
