// Test main for every imsmc test binary: fixes a default RapidCheck seed (unless RC_PARAMS is
// set) and prints the configuration in force, so any run can be replayed (docs/testing.md).
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv) {
  if (std::getenv("RC_PARAMS") == nullptr) setenv("RC_PARAMS", IMSMC_DEFAULT_RC_PARAMS, 0);
  const auto seed = rc::detail::configuration().testParams.seed;  // RapidCheck logs its config
  std::cout << "imsmc tests: RC_PARAMS=\"" << std::getenv("RC_PARAMS") << "\", RapidCheck seed " << seed
            << " (replay a run with the same RC_PARAMS; docs/testing.md)" << std::endl;
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
