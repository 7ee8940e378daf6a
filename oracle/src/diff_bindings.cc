// The registry of differential bindings, in a fixed order (summaries list cores in this order).
#include "imsmc/oracle/diff.hpp"

namespace imsmc::oracle {

std::vector<std::unique_ptr<CoreBinding>> make_bindings() {
  std::vector<std::unique_ptr<CoreBinding>> bindings;
  return bindings;
}

}  // namespace imsmc::oracle
