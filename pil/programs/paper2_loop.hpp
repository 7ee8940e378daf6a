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

/// The full-state loop (block control on the plant's Psi and TL, [P2 step 1]), printing one
/// block-control row per sample. `measure_motor` says which step the `insns` column counts: the block
/// control's or the motor's. Returns the number of fault statuses.
template <typename T, typename StepControl, typename StepMotor>
int run_full_state(imsmc::production::BlockControl<T>& control, imsmc::production::MotorDiscrete<T>& motor,
                   const InstructionCounter& counter, bool measure_motor, StepControl step_control,
                   StepMotor step_motor) {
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
  return faults;
}

}  // namespace pil

#endif  // IMSMC_PIL_PROGRAMS_PAPER2_LOOP_HPP
