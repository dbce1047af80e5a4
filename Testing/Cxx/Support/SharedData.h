// Access to ../shared/data test meshes: tests that need them skip with a message when the folder is absent.
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace cmtest
{

/// Full path of a file in the shared data folder, or "" when it is absent.
std::string SharedDataFile(const std::string& name);

} // namespace cmtest

/// Sets `var` to the shared data file's path, or skips the test when ../shared/data is absent.
#define CM_REQUIRE_SHARED_FILE(var, name)                                                                      \
  const std::string var = cmtest::SharedDataFile(name);                                                        \
  if (var.empty())                                                                                             \
  {                                                                                                            \
    GTEST_SKIP() << "shared test data " << (name) << " not found (../shared/data is absent in this clone)";    \
  }
