#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace depthcue::app {

// The tokens after a subcommand's name, consumed option by option. Every accessor removes
// what it reads; finish() rejects whatever is left, so a misspelt option is never ignored.
// Options take "--name VALUE" or "--name=VALUE". Errors are UsageError naming the command.
class Args {
public:
  Args(std::string command, std::vector<std::string> tokens);

  const std::string& command() const { return command_; }

  // --name present without a value.
  bool flag(std::string_view name);
  // Last value of --name, if given.
  std::optional<std::string> option(std::string_view name);
  // Every value of a repeatable --name, in order.
  std::vector<std::string> options(std::string_view name);
  // --name parsed as a number; throws when present but not a finite number.
  std::optional<double> number(std::string_view name);
  std::optional<long long> integer(std::string_view name);

  // The next positional argument; throws naming `what` when there is none.
  std::string positional(std::string_view what);
  // All remaining positional arguments (call after the options have been read).
  std::vector<std::string> positionals();
  // True, and the word consumed, when the first argument is `word` (a subcommand word such
  // as analyze's "focus-stack"); false otherwise.
  bool leadingWord(std::string_view word);
  bool empty() const { return tokens_.empty(); }

  // Throws for any token not consumed.
  void finish() const;

  // Strict parsing helpers shared by commands (whole text must be a number).
  static std::optional<double> parseDouble(std::string_view text);
  static std::optional<long long> parseInteger(std::string_view text);
  double toReal(std::string_view text, std::string_view what) const;
  // "a,b,c": exactly `count` comma-separated numbers; `what` names the option and the shape
  // in the error, e.g. "--eye: '1,2' is not X,Y,Z (numbers in mm)".
  std::vector<double> toNumberList(std::string_view text, std::size_t count, std::string_view what,
                                   std::string_view shape) const;
  long long toInteger(std::string_view text, std::string_view what) const;

  // Throws UsageError with the message prefixed by "depthcue <command>: ".
  [[noreturn]] void fail(std::string_view message) const;

private:
  std::optional<std::string> take(std::string_view name, bool wantValue);

  std::string command_;
  std::vector<std::string> tokens_;
};

} // namespace depthcue::app
