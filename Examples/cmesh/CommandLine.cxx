#include "CommandLine.h"
#ifdef CM_HAVE_RENDERING
#include "Pictures.h"
#endif

#include <cmath>
#include <iostream>

namespace cmesh
{

std::string Arguments::Get(const std::string& name, const std::string& fallback) const
{
  const auto it = this->Values.find(name);
  return it == this->Values.end() ? fallback : it->second;
}

double Arguments::GetDouble(const std::string& name, double fallback) const
{
  const auto it = this->Values.find(name);
  if (it == this->Values.end())
  {
    return fallback;
  }
  try
  {
    size_t used = 0;
    const double value = std::stod(it->second, &used);
    if (used == it->second.size() && std::isfinite(value)) // std::stod also reads "nan" and "inf"
    {
      return value;
    }
  }
  catch (const std::exception&)
  {
  }
  throw BadInput(name + " expects a finite number, got '" + it->second + "'");
}

int Arguments::GetInt(const std::string& name, int fallback) const
{
  const auto it = this->Values.find(name);
  if (it == this->Values.end())
  {
    return fallback;
  }
  try
  {
    size_t used = 0;
    const int value = std::stoi(it->second, &used);
    if (used == it->second.size())
    {
      return value;
    }
  }
  catch (const std::exception&)
  {
  }
  throw BadInput(name + " expects an integer, got '" + it->second + "'");
}

std::map<std::string, Command>& Commands()
{
  static std::map<std::string, Command> commands;
  return commands;
}

CommandRegistrar::CommandRegistrar(Command command)
{
  const std::string name = command.Name;
  Commands()[name] = std::move(command);
}

Arguments ParseArguments(const Command& command, int argc, char* argv[], int first)
{
  Arguments args;
  for (int i = first; i < argc; ++i)
  {
    const std::string word = argv[i];
    if (word.size() > 1 && word[0] == '-' && !(word.size() > 1 && (std::isdigit(word[1]) || word[1] == '.')))
    {
      std::string name = word, value;
      const size_t eq = word.find('=');
      const bool inlineValue = word.rfind("--", 0) == 0 && eq != std::string::npos;
      if (inlineValue)
      {
        name = word.substr(0, eq);
        value = word.substr(eq + 1);
      }
      if (command.ValueOptions.count(name))
      {
        if (!inlineValue)
        {
          if (i + 1 >= argc)
          {
            throw BadInput("option " + name + " needs a value (see cmesh " + command.Name + " --help)");
          }
          value = argv[++i];
        }
        args.Values[name] = value;
      }
      else if (command.FlagOptions.count(name) && !inlineValue)
      {
        args.Flags.insert(name);
      }
      else
      {
        throw BadInput("unknown option " + word + " for cmesh " + command.Name + " (see cmesh " + command.Name +
          " --help)");
      }
    }
    else
    {
      args.Positional.push_back(word);
    }
  }
  return args;
}

void PrintJson(const Json& object)
{
  std::cout << object.dump(2) << std::endl;
}

Json GlobalUntanglingJson(int invertedBefore, int invertedAfter, int rounds, double ms)
{
  return Json{ { "inverted_before", invertedBefore }, { "inverted_after", invertedAfter }, { "rounds", rounds },
    { "ms", ms } };
}

Json SingularEdgesJson(const std::map<int, int>& interior, const std::map<int, int>& boundary)
{
  Json result = Json::object();
  for (const auto& [name, counts] : { std::make_pair("interior", &interior), std::make_pair("boundary", &boundary) })
  {
    Json byValence = Json::object();
    int total = 0;
    for (const auto& [valence, count] : *counts)
    {
      byValence[std::to_string(valence)] = count;
      total += count;
    }
    result[name] = byValence;
    result[std::string(name) + "_count"] = total;
  }
  return result;
}

bool PictureRequested(const Arguments& args, std::array<int, 2>& size)
{
  if (!args.Has("--png"))
  {
    if (args.Has("--png-size"))
    {
      throw BadInput("--png-size needs --png");
    }
    return false;
  }
#ifdef CM_HAVE_RENDERING
  size = ParsePictureSize(args.Get("--png-size", "800x600"));
  if (!HaveDisplay())
  {
    throw BadInput("--png needs an X display (DISPLAY is unset): run under xvfb-run -a");
  }
  return true;
#else
  (void)size;
  throw BadInput("--png: this cmesh was built without VTK rendering");
#endif
}

} // namespace cmesh
