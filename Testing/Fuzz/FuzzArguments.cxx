// libFuzzer target for cmesh's argument parsing (Examples/cmesh/CommandLine.cxx): the input is split at NUL bytes
// into argv words and parsed against a command with the value options and switches cmesh's commands use; then
// every value option is read as a number and an integer. Pass: only cmesh::BadInput is thrown (which cmesh turns
// into exit code 2 with a message), never anything else, no crash, hang or sanitizer report.
#include "CommandLine.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const cmesh::Command command = [] {
    cmesh::Command c;
    c.Name = "fuzz";
    c.ValueOptions = { "-o", "--target-quads", "--size", "--genus", "--resolution", "--class", "--method",
      "--cycles-in", "--cycles-out", "--png", "--png-size", "--area-balance", "--edge", "--scale" };
    c.FlagOptions = { "--json", "--sweepable", "--no-untangle" };
    return c;
  }();

  std::vector<std::string> words{ "cmesh", "fuzz" };
  std::string word;
  for (size_t i = 0; i < size; ++i)
  {
    if (data[i] == 0)
    {
      words.push_back(word);
      word.clear();
    }
    else
    {
      word += static_cast<char>(data[i]);
    }
  }
  words.push_back(word);
  std::vector<char*> argv;
  for (std::string& w : words)
  {
    argv.push_back(w.data());
  }
  argv.push_back(nullptr);

  try
  {
    const cmesh::Arguments args = cmesh::ParseArguments(command, static_cast<int>(words.size()), argv.data(), 2);
    for (const auto& [name, value] : args.Values)
    {
      if (!command.ValueOptions.count(name))
      {
        std::fprintf(stderr, "parsed a value for an unknown option %s\n", name.c_str());
        std::abort();
      }
      try
      {
        (void)args.GetDouble(name, 0.0);
      }
      catch (const cmesh::BadInput&)
      {
      }
      try
      {
        (void)args.GetInt(name, 0);
      }
      catch (const cmesh::BadInput&)
      {
      }
    }
    std::array<int, 2> pictureSize{};
    try
    {
      (void)cmesh::PictureRequested(args, pictureSize);
    }
    catch (const cmesh::BadInput&)
    {
    }
  }
  catch (const cmesh::BadInput&)
  {
  }
  return 0;
}
