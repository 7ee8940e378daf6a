// Eval ops of the motor module: motor.discrete_step, motor.continuous_rhs,
// motor.continuous_flow on paper 2's alpha-beta model (docs/cli.md; field names binding).
// Everything runs at MpDyn, the `--digits` precision set by `imsmc eval`.
#include <string>

#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/motor_paper2.hpp"

namespace imsmc::oracle {

namespace {

using reference::MotorState2;
using reference::MpDyn;
using reference::Voltage2;

MotorState2<MpDyn> read_state(const Json& request) {
  const Json& x = require(request, "x");
  reject_unknown_fields(x, {"omega", "psi_alpha", "psi_beta", "i_alpha", "i_beta", "theta"}, "x");
  auto field = [&x](const char* name) {
    return read_scalar<MpDyn>(require(x, name, "x"), join_path("x", name));
  };
  return {field("omega"), field("psi_alpha"), field("psi_beta"),
          field("i_alpha"), field("i_beta"),  field("theta")};
}

Voltage2<MpDyn> read_voltage(const Json& request) {
  const Json& u = require(request, "u");
  reject_unknown_fields(u, {"u_alpha", "u_beta"}, "u");
  return {read_scalar<MpDyn>(require(u, "u_alpha", "u"), "u.u_alpha"),
          read_scalar<MpDyn>(require(u, "u_beta", "u"), "u.u_beta")};
}

/// The sampling period T [s]; must be > 0 and at most kMaxMotorPeriodSeconds (the flow
/// integrates over T at working precision: its cost grows with T).
MpDyn read_period(const Json& request) {
  const MpDyn T = read_scalar<MpDyn>(require(request, "T"), "T");
  if (!(T > 0)) throw InputError("out_of_range", "T", "sampling period must be > 0");
  check_motor_period(T, "T");
  return T;
}

Json write_state(const MotorState2<MpDyn>& x) {
  return Json{{"omega", write_scalar(x.omega)},       {"psi_alpha", write_scalar(x.psi_alpha)},
              {"psi_beta", write_scalar(x.psi_beta)}, {"i_alpha", write_scalar(x.i_alpha)},
              {"i_beta", write_scalar(x.i_beta)},     {"theta", write_scalar(x.theta)}};
}

// An op that advances the motor over one sample: reads motor, T, x, u and TL (in this order),
// writes advance(motor, T, x, u, TL) as "x".
template <typename Advance>
EvalHandler sample_op(Advance advance) {
  return [advance](const Json& request) {
    reject_unknown_fields(request, {"op", "id", "motor", "T", "x", "u", "TL"}, "");
    const auto motor = read_motor<MpDyn>(require(request, "motor"), "motor");
    const MpDyn T = read_period(request);
    const auto x = read_state(request);
    const auto u = read_voltage(request);
    const MpDyn TL = read_scalar<MpDyn>(require(request, "TL"), "TL");
    return Json{{"x", write_state(advance(motor, T, x, u, TL))}};
  };
}

}  // namespace

void register_motor_ops(EvalRegistry& registry) {
  registry["motor.discrete_step"] = with_enclosure(
      "motor.discrete_step", sample_op([](const auto&... in) { return reference::paper2_discrete_step(in...); }));
  registry["motor.continuous_rhs"] = [](const Json& request) {
    reject_unknown_fields(request, {"op", "id", "motor", "x", "u", "TL"}, "");
    const auto motor = read_motor<MpDyn>(require(request, "motor"), "motor");
    const auto x = read_state(request);
    const auto u = read_voltage(request);
    const MpDyn TL = read_scalar<MpDyn>(require(request, "TL"), "TL");
    return Json{{"dx", write_state(reference::paper2_continuous_rhs(motor, x, u, TL))}};
  };
  registry["motor.continuous_flow"] =
      sample_op([](const auto&... in) { return reference::paper2_continuous_flow(in...); });
}

}  // namespace imsmc::oracle
