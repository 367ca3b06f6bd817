#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace CLI {
class App;
class Option;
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

/// The exit status of a file or folder the system would not write or read (a full disk, a
/// read-only folder, an I/O error): EX_IOERR of sysexits.h. One line on stderr names the path and
/// the system's reason.
inline constexpr int kIoFailure = 74;

/// The exit status of a failure inside the program itself (EX_SOFTWARE of sysexits.h): an
/// exception no command expected, reported as one line rather than an abort.
inline constexpr int kInternalError = 70;

/// A number flag that must be finite (CLI11 reads "nan" and "inf" as numbers).
const CLI::Validator& finiteNumber();

/// A seed flag: a whole number from 0 to 2^64 - 1 (CLI11 would wrap "-5" into a huge seed).
const CLI::Validator& wholeSeed();

/// Adds the `--overwrite` flag every subcommand writing results has, with one help text so that
/// all say the same rule.
void addOverwriteFlag(CLI::App& command, bool& overwrite);

/// Adds `--bag-points-every N` (a bag's point cloud every N-th frame, 0: none), one help text for
/// run and study.
void addBagPointsFlag(CLI::App& command, int& points_every);

/// The seed of the trial a subcommand is to run, when `--seed` was given.
struct TrialChoice {
  std::uint64_t seed = 0;
  CLI::Option* seed_given = nullptr;  ///< true once parsed when --seed was on the command line
};

/// Adds the flags that name one trial: SCENARIO (a scenario file, or a study file, whose trial
/// `--condition` and `--seed` pick) and `--seed`. `purpose` ends the help texts ("replay", ...).
void addTrialChoiceFlags(CLI::App& command, std::string& scenario_file, std::string& condition,
                         TrialChoice& choice, const std::string& purpose);

/// Whether stderr is a terminal, for a progress line kept up to date rather than one per trial.
[[nodiscard]] bool stderrIsTerminal();

}  // namespace corridor::tools
