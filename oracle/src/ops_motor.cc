// Eval ops of the motor module (filled by its issue).
#include "imsmc/oracle/eval.hpp"

namespace imsmc::oracle {

void register_motor_ops(EvalRegistry&) {}

}  // namespace imsmc::oracle
