#pragma once

#include <functional>

namespace CLI {
class App;
class Validator;
}  // namespace CLI

namespace corridor::tools {

/// A subcommand as main sees it: its flags, added to the app by the command's own file, and what
/// runs it once they are parsed (its exit status).
struct Subcommand {
  CLI::App* flags = nullptr;
  std::function<int()> run;
};

/// The exit status of a bad input (a flag, a file, a folder): one line on stderr names it.
inline constexpr int kBadInput = 2;

/// A number flag that must be finite (CLI11 reads "nan" and "inf" as numbers).
const CLI::Validator& finiteNumber();

/// A seed flag: a whole number from 0 to 2^64 - 1 (CLI11 would wrap "-5" into a huge seed).
const CLI::Validator& wholeSeed();

/// Adds the `--overwrite` flag every subcommand writing results has, with one help text so that
/// all say the same rule.
void addOverwriteFlag(CLI::App& command, bool& overwrite);

/// Whether stderr is a terminal, for a progress line kept up to date rather than one per trial.
[[nodiscard]] bool stderrIsTerminal();

}  // namespace corridor::tools
