// cmesh: the ConformalMeshing command-line tool. `cmesh --help` lists the commands.
#include "CommandLine.h"

#include <iostream>
#if defined(__GLIBC__)
#include <cstdint>
#include <cstdlib>
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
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

#if defined(__GLIBC__)
// Touching fresh pages is costly, notably in virtual machines: a page fault every 4 kB (35 000 of them in
// `cmesh oneform` on 100k vertices, a tenth of its time). Keep freed blocks in the heap for reuse instead of
// returning them to the system, grow the heap once by HeapReserve of address space (no memory is used until
// touched), and ask for transparent huge pages on it (Debian gives them on request only): 2 MB per fault.
// Blocks above glibc's largest mmap threshold (32 MB) are still mmapped; the sparse factors advise their own.
constexpr int HeapReserve = 1 << 30;

void UseHugePagesForTheHeap()
{
  mallopt(M_ARENA_MAX, 1); // the factorization's thread allocates from this heap too, not from an arena of its own
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, HeapReserve);
  mallopt(M_TOP_PAD, HeapReserve);
  // A block just below the mmap threshold comes from the heap and makes it grow, by HeapReserve more.
  void* probe = std::malloc(31 << 20);
  const std::uintptr_t page = 2 << 20;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(probe) + page - 1) / page * page;
  const std::uintptr_t end = reinterpret_cast<std::uintptr_t>(sbrk(0)) / page * page;
  if (end > begin)
  {
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE); // advice only: failure changes nothing
  }
  std::free(probe);
  mallopt(M_TOP_PAD, 16 << 20);
}
#endif

} // namespace

int main(int argc, char* argv[])
{
#if defined(__GLIBC__)
  UseHugePagesForTheHeap();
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
