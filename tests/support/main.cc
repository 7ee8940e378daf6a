// Test main for every imsmc test binary: fixes a default RapidCheck seed (unless RC_PARAMS is
// set) and prints the configuration in force, so any run can be replayed (docs/testing.md).
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv) {
  if (std::getenv("RC_PARAMS") == nullptr) setenv("RC_PARAMS", IMSMC_DEFAULT_RC_PARAMS, 0);
  std::cout << "RC_PARAMS=\"" << std::getenv("RC_PARAMS") << "\" (RapidCheck seed "
            << rc::detail::configuration().testParams.seed << ")" << std::endl;
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
