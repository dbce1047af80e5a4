#include "SharedData.h"

#include <fstream>

namespace cmtest
{

std::string SharedDataFile(const std::string& name)
{
  const char* overrideDir = std::getenv("CM_SHARED_DATA_DIR");
  const std::string dir = overrideDir ? overrideDir : CM_SHARED_DATA_DIR;
  const std::string path = dir + "/" + name;
  std::ifstream probe(path);
  return probe.good() ? path : std::string();
}

} // namespace cmtest
