#pragma once

#include <stdexcept>
#include <string>

namespace depthcue {

// Root of every exception depthcue throws for a user-reachable problem. The message is the
// complete line shown to the user ("file:line: field: what is wrong"); main() maps any Error
// to exit code 2.
class Error : public std::runtime_error {
public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// Bad command-line usage: unknown subcommand or option, missing or malformed argument.
class UsageError : public Error {
public:
  using Error::Error;
};

// A file that could not be opened, read or written.
class IoError : public Error {
public:
  using Error::Error;
};

// Input that parses but whose content is not acceptable (malformed row, impossible value).
class InputError : public Error {
public:
  using Error::Error;
};

// A computation whose input admits no answer (e.g. Welch's ANOVA with a group of one).
class DomainError : public Error {
public:
  using Error::Error;
};

} // namespace depthcue
