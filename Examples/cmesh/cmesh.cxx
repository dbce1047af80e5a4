// cmesh: the ConformalMeshing command-line tool. `cmesh --help` lists the commands.
#include "CommandLine.h"

#include <iostream>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#ifndef CM_VERSION
#define CM_VERSION "0.1.0"
#endif

namespace
{

void PrintUsage(std::ostream& out)
{
  out << "usage: cmesh COMMAND [ARGS...]\n\n"
      << "Structured quad and hex meshes by computational conformal geometry.\n\ncommands:\n";
  for (const auto& [name, command] : cmesh::Commands())
  {
    out << "  " << name << std::string(name.size() < 12 ? 12 - name.size() : 1, ' ') << command.Summary << "\n";
  }
  out << "\nRun 'cmesh COMMAND --help' for a command's arguments. Exit codes: 0 success, 2 bad input, "
         "1 no valid result (the reason is printed) or internal error.\n";
}

} // namespace

int main(int argc, char* argv[])
{
#if defined(__GLIBC__)
  // Touching fresh pages is costly (notably in virtual machines): keep freed blocks in the heap for reuse by the
  // next step instead of returning every large block to the system.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")
  {
    PrintUsage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? cmesh::ExitBadInput : cmesh::ExitOk;
  }
  if (std::string(argv[1]) == "--version")
  {
    std::cout << "cmesh " << CM_VERSION << std::endl;
    return cmesh::ExitOk;
  }
  const auto it = cmesh::Commands().find(argv[1]);
  if (it == cmesh::Commands().end())
  {
    std::cerr << "cmesh: unknown command '" << argv[1] << "'\n\n";
    PrintUsage(std::cerr);
    return cmesh::ExitBadInput;
  }
  const cmesh::Command& command = it->second;
  for (int i = 2; i < argc; ++i)
  {
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h")
    {
      std::cout << command.Usage << std::endl;
      return cmesh::ExitOk;
    }
  }
  try
  {
    return command.Run(cmesh::ParseArguments(command, argc, argv, 2));
  }
  catch (const cmesh::BadInput& error)
  {
    std::cerr << "cmesh " << command.Name << ": " << error.what() << std::endl;
    return cmesh::ExitBadInput;
  }
  catch (const cmesh::Failure& error)
  {
    std::cerr << "cmesh " << command.Name << ": " << error.what() << std::endl;
    return cmesh::ExitInternalError;
  }
  catch (const std::exception& error)
  {
    std::cerr << "cmesh " << command.Name << ": internal error: " << error.what() << std::endl;
    return cmesh::ExitInternalError;
  }
}
