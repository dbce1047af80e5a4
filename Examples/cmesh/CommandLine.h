// Shared machinery of the `cmesh` tool: command registry, option parsing, exit codes, JSON output.
// Each command lives in its own Command<Name>.cxx and registers itself with a static CommandRegistrar.
#pragma once

#include "Timing.h"

#include <vtk_nlohmannjson.h>
#include VTK_NLOHMANN_JSON(json.hpp)

#include <array>
#include <chrono>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace cmesh
{

using Json = nlohmann::json;

/// Exit codes: 0 success, 1 no valid result (Failure: the reason) or internal error, 2 bad input (message on stderr).
enum ExitCode
{
  ExitOk = 0,
  ExitInternalError = 1,
  ExitBadInput = 2,
};

/// Thrown for problems with the user's input or arguments; main() prints it and exits with 2.
struct BadInput : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Thrown when a step cannot give a result for a known reason (a filter's error such as no quad mesh passing the
/// validation gate, or a missing X display for pictures); main() prints the reason and exits with 1.
struct Failure : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Parsed arguments: positional ones in order, `--name value` options and `--flag` switches.
struct Arguments
{
  std::vector<std::string> Positional;
  std::map<std::string, std::string> Values;
  std::set<std::string> Flags;

  bool Has(const std::string& name) const { return this->Flags.count(name) || this->Values.count(name); }
  std::string Get(const std::string& name, const std::string& fallback = "") const;
  double GetDouble(const std::string& name, double fallback) const;
  int GetInt(const std::string& name, int fallback) const;
};

struct Command
{
  std::string Name;
  std::string Summary;
  std::string Usage;                    // full help text shown by `cmesh NAME --help`
  std::set<std::string> ValueOptions;   // options that take a value, e.g. "-o", "--size"
  std::set<std::string> FlagOptions;    // switches, e.g. "--json"
  std::function<int(const Arguments&)> Run;
};

std::map<std::string, Command>& Commands();

struct CommandRegistrar
{
  explicit CommandRegistrar(Command command);
};

/// Parses argv[first..] against the command's options; throws BadInput on unknown options or missing values.
Arguments ParseArguments(const Command& command, int argc, char* argv[], int first);

/// Milliseconds elapsed since `start` (the core's helper).
using cm::MillisecondsSince;

/// `--png F [--png-size WxH]` of a command: false without --png (--png-size alone is BadInput). With it, throws
/// BadInput when this cmesh was built without VTK rendering or there is no X display (a render would abort), and
/// sets `size` (default 800x600). Call it before the work, so that a picture that cannot be made fails fast.
bool PictureRequested(const Arguments& args, std::array<int, 2>& size);

/// Prints exactly one JSON object on stdout.
void PrintJson(const Json& object);

/// The singular edges of a hex mesh (cm::HexSingularEdges, as two valence → count maps) as
/// {"interior": {"3": n, ...}, "boundary": {...}, "interior_count": N, "boundary_count": M}.
Json SingularEdgesJson(const std::map<int, int>& interior, const std::map<int, int>& boundary);
/// The global untangling of a hex mesh (cm::HexUntanglingStatistics): the inverted hexes the local untangling left
/// it (0: it did not run), those it left, its rounds of ε and its time.
Json GlobalUntanglingJson(int invertedBefore, int invertedAfter, int rounds, double ms);

} // namespace cmesh
