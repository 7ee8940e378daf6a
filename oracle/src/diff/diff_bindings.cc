// The registry of differential bindings, in a fixed order (summaries list cores in this order).
#include "imsmc/oracle/diff/diff.hpp"

namespace imsmc::oracle {

void add_pr_sector_bindings(std::vector<std::unique_ptr<CoreBinding>>& bindings);  // diff_pr_sector.cc
void add_paper2_bindings(std::vector<std::unique_ptr<CoreBinding>>& bindings);     // diff_paper2.cc

std::vector<std::unique_ptr<CoreBinding>> make_bindings() {
  std::vector<std::unique_ptr<CoreBinding>> bindings;
  add_pr_sector_bindings(bindings);
  add_paper2_bindings(bindings);
  return bindings;
}

}  // namespace imsmc::oracle
