#pragma once

// The errors depthcue throws for user-reachable problems, and the one form they are shown in.
//
// An Error holds what is wrong (the message), where (an optional SourceLocation: file, line,
// column, field) and what the program was doing (a context chain, outermost first). what()
// is the one-line form every command prints:
//
//   context: ... : file:line:column: field: message
//
// so "protocol.xml:12:5: element <projector> attribute 'xMm': required" and
// "a.csv:4: column 'rt_ms': not a number: 'x'" are one Error each, built from parts rather
// than from strings that later code must take apart again. main() maps any Error to exit
// code 2.

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace depthcue {

// Where in an input a problem is. Every part is optional: a file alone ("a.csv: cannot
// open"), a file and line (CSV rows), file, line and column (XML), with or without a field
// (an XML element and attribute, a CSV column, a header key) that the message is about.
struct SourceLocation {
  std::string file;
  int line = 0;   // from 1; 0 = no line
  int column = 0; // from 1, in characters; 0 = no column
  std::string field;

  // "file:line:column: field" with the missing parts (and their separators) left out.
  std::string text() const {
    // Appends only: GCC 12 warns (-Wrestrict, falsely) on "literal" + std::string here.
    std::string out = file;
    if (line > 0) {
      if (!out.empty()) {
        out.append(":");
      }
      out.append(std::to_string(line));
      if (column > 0) {
        out.append(":").append(std::to_string(column));
      }
    }
    if (!field.empty()) {
      if (!out.empty()) {
        out.append(": ");
      }
      out.append(field);
    }
    return out;
  }
};

// Root of every exception depthcue throws for a user-reachable problem.
class Error : public std::runtime_error {
public:
  // A message that is already the whole line (usage text, messages with no input place).
  explicit Error(std::string message) : Error(std::move(message), std::nullopt) {}
  Error(std::string message, std::optional<SourceLocation> where)
      : std::runtime_error(message), message_(std::move(message)), where_(std::move(where)) {
    format();
  }

  // The one-line form: context, location, message.
  const char* what() const noexcept override { return line_.c_str(); }

  // What is wrong, without location or context.
  const std::string& message() const { return message_; }
  const std::optional<SourceLocation>& location() const { return where_; }
  // Outermost first, as printed.
  const std::vector<std::string>& context() const { return context_; }

  // Adds what the caller was doing, printed before everything added earlier; for
  // `catch (Error& e) { e.withContext("reading protocol p.xml"); throw; }`, which rethrows
  // the same object, so the derived type survives.
  Error& withContext(std::string what) {
    context_.insert(context_.begin(), std::move(what));
    format();
    return *this;
  }

  // Sets the location where the thrower could not know it (a parser of a value that is told
  // later which file and line the value came from). A location already set is kept, since
  // the innermost place is the most precise.
  Error& withLocation(SourceLocation where) {
    if (!where_) {
      where_ = std::move(where);
      format();
    }
    return *this;
  }

private:
  void format() {
    line_.clear();
    for (const std::string& c : context_) {
      line_ += c + ": ";
    }
    if (where_) {
      if (const std::string place = where_->text(); !place.empty()) {
        line_ += place + ": ";
      }
    }
    line_ += message_;
  }

  std::string message_;
  std::optional<SourceLocation> where_;
  std::vector<std::string> context_;
  std::string line_;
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

// A public call made in a state that does not allow it (a controller asked for a stimulus
// before configure()). A bug in the calling code, not in the user's input, so it is not an
// Error and exits like any other crash; the message names the call and the reason, in every
// build type (an assert says nothing and vanishes in Release).
class StateError : public std::logic_error {
public:
  StateError(const std::string& call, const std::string& why)
      : std::logic_error(call + ": " + why) {}
};

// Throws StateError(call, why) unless `holds`.
inline void requireState(bool holds, const char* call, const char* why) {
  if (!holds) {
    throw StateError(call, why);
  }
}

} // namespace depthcue
