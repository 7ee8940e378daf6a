// Eval ops of the laws module (filled by its issue).
#include "imsmc/oracle/eval.hpp"

namespace imsmc::oracle {

void register_law_ops(EvalRegistry&) {}

}  // namespace imsmc::oracle
