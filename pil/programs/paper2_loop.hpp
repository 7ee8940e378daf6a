// The closed loop of the paper-2 programs ([P2 scenario]): the production MotorDiscrete as the
// plant (T = 1 ms, omega(0) = 0, Psi(0) = (0.001, 0.001) Wb, I(0) = 0), speed reference
// 70 sin(3t) rad/s, squared-flux reference 0.2 (1 - e^(-t/0.01)) Wb^2, load -1.1 N m (the first
// half-period of the square wave); 500 samples (0.5 s). The references are formed in double and
// rounded to the scalar, as the controller sees them; the trace prints what it saw.
#ifndef IMSMC_PIL_PROGRAMS_PAPER2_LOOP_HPP
#define IMSMC_PIL_PROGRAMS_PAPER2_LOOP_HPP

#include <imsmc/production.hpp>

#include <cmath>
#include <cstdint>

#include "pil.hpp"

namespace pil {

inline constexpr int kPaper2Samples = 500;
inline constexpr double kPaper2Period = 0.001;
inline constexpr double kPaper2Load = -1.1;

template <typename T>
imsmc::production::BlockControlInput<T> references_at(int k) {
  imsmc::production::BlockControlInput<T> in{};
  for (int j = 0; j < 3; ++j) {
    const double t = (k + j) * kPaper2Period;
    in.omega_r[j] = static_cast<T>(70.0 * std::sin(3.0 * t));
    in.psi_r[j] = static_cast<T>(0.2 * (1.0 - std::exp(-t / 0.01)));
  }
  in.TL = static_cast<T>(kPaper2Load);
  return in;
}

template <typename T>
imsmc::production::MotorState<T> paper2_initial_state() {
  return {T(0), T(0.001), T(0.001), T(0), T(0), T(0)};
}

/// The block-control columns of `imsmc check` for one row (after k): the measurements, Psi and
/// TL as the controller saw them, Im_hat before the step, the references and the applied u.
template <typename T>
void block_control_cells(const imsmc::production::BlockControlInput<T>& in, T theta, T im_hat,
                         const imsmc::production::BlockControlOutput<T>& out) {
  cell(in.omega);
  cell(in.psi_alpha);
  cell(in.psi_beta);
  cell(in.i_alpha);
  cell(in.i_beta);
  cell(theta);
  cell(in.TL);
  cell(im_hat);
  for (T w : in.omega_r) cell(w);
  for (T p : in.psi_r) cell(p);
  cell(out.u[0]);
  cell(out.u[1]);
}

inline constexpr const char* kBlockControlHeader =
    "k,omega,psi_alpha,psi_beta,i_alpha,i_beta,theta,TL,Im_hat,omega_r0,omega_r1,omega_r2,"
    "psi_r0,psi_r1,psi_r2,u_alpha,u_beta";

/// The out-of-line steps the programs measure (templates in namespace pil, whose symbols
/// scripts/pil names as the roots of the stack chains), so that a measured interval is one call
/// as firmware makes it.
template <typename T>
[[gnu::noinline]] void step_control(imsmc::production::BlockControl<T>& law,
                                    const imsmc::production::BlockControlInput<T>& in,
                                    imsmc::production::BlockControlOutput<T>& out) {
  out = law.step(in);
}

template <typename T>
[[gnu::noinline]] void step_motor(imsmc::production::MotorDiscrete<T>& motor, T ua, T ub, T load,
                                  typename imsmc::production::MotorDiscrete<T>::Output& out) {
  out = motor.step(ua, ub, load);
}

/// The full-state program (block control on the plant's Psi and TL, [P2 step 1]): header
/// comments, one block-control row per sample, the footer comment. `measure_motor` says which
/// step the `insns` column counts: the block control's or the motor's. Returns the program's exit
/// status (0 when no step returned a fault status).
template <typename T>
int run_full_state(const char* core, const imsmc::production::BlockControlGains<T>& control_gains,
                   const imsmc::production::MotorDiscreteGains<T>& motor_gains, bool measure_motor) {
  imsmc::production::BlockControl<T> control(control_gains);
  imsmc::production::MotorDiscrete<T> motor(motor_gains, paper2_initial_state<T>());
  const InstructionCounter counter;
  header_comment(core, IMSMC_PIL_SCALAR_NAME, counter);
  put(kBlockControlHeader);
  put(",insns\n");
  int faults = 0;
  for (int k = 0; k < kPaper2Samples; ++k) {
    const imsmc::production::MotorState<T> x = motor.state();
    imsmc::production::BlockControlInput<T> in = references_at<T>(k);
    in.omega = x.omega, in.i_alpha = x.i_alpha, in.i_beta = x.i_beta;
    in.psi_alpha = x.psi_alpha, in.psi_beta = x.psi_beta;
    const T im_hat = control.im_hat();
    imsmc::production::BlockControlOutput<T> out{};
    typename imsmc::production::MotorDiscrete<T>::Output next{};
    const std::uint32_t control_insns = counter.count([&] { step_control(control, in, out); });
    if (imsmc::production::is_fault(out.status)) ++faults;
    const std::uint32_t motor_insns = counter.count([&] { step_motor(motor, out.u[0], out.u[1], in.TL, next); });
    if (imsmc::production::is_fault(next.status)) ++faults;
    put_uint(static_cast<std::uint64_t>(k));
    block_control_cells(in, x.theta, im_hat, out);
    end_row(measure_motor ? motor_insns : control_insns);
  }
  footer_comment(kPaper2Samples, faults);
  return faults == 0 ? 0 : 1;
}

}  // namespace pil

#endif  // IMSMC_PIL_PROGRAMS_PAPER2_LOOP_HPP
