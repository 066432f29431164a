#pragma once

// Sets or unsets one environment variable for the lifetime of the object and restores what
// was there before (the value, or its absence), also when a check fails and the test unwinds.
// Child processes (the real binary) inherit the setting.

#include <cstdlib>
#include <optional>
#include <string>

namespace depthcue::test {

class ScopedEnv {
public:
  // `value` empty: the variable is unset.
  ScopedEnv(std::string name, const std::optional<std::string>& value) : name_(std::move(name)) {
    if (const char* old = std::getenv(name_.c_str())) {
      saved_ = old;
    }
    if (value) {
      setenv(name_.c_str(), value->c_str(), 1);
    } else {
      unsetenv(name_.c_str());
    }
  }
  ~ScopedEnv() {
    if (saved_) {
      setenv(name_.c_str(), saved_->c_str(), 1);
    } else {
      unsetenv(name_.c_str());
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
  std::string name_;
  std::optional<std::string> saved_;
};

} // namespace depthcue::test
