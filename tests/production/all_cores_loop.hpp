// One fixed loop through every production core, for the tests that need "every core, many
// steps" without caring what the signals mean: the zero-allocation test (counts around run())
// and the vectoriser bit-identity test (compares the output hashes of copies of one program
// built with different flags). The paper-1 laws see test signals; block control, the flux/load
// observer and the discrete motor close the paper-2 loop; field orientation and the transforms
// ride along.
#ifndef IMSMC_TESTS_PRODUCTION_ALL_CORES_LOOP_HPP
#define IMSMC_TESTS_PRODUCTION_ALL_CORES_LOOP_HPP

#include <cmath>
#include <cstdint>
#include <cstring>

#include "imsmc/production.hpp"

namespace imsmc::production::test {

/// FNV-1a over the bit patterns of the values folded in: equal hashes mean (up to a 2^-64
/// collision) that two runs produced the same bits, -0 and NaN payloads included.
class BitHash {
 public:
  template <typename V>
  void add(const V& value) noexcept {
    unsigned char bytes[sizeof(V)];
    std::memcpy(bytes, &value, sizeof(V));
    for (unsigned char b : bytes) state_ = (state_ ^ b) * 0x100000001b3ULL;
  }
  std::uint64_t value() const noexcept { return state_; }

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ULL;
};

/// Every production core at T, built from fixed gains (Table 1 machine, T = 1 ms; the paper-1
/// laws from a hand-rounded position-model design). Construction does the gain computations;
/// run() only steps the cores (no allocation, no exception).
template <typename T>
class AllCoresLoop {
 public:
  AllCoresLoop()
      : discrete_(PrSectorDiscreteGains<T, 2>::from_design(kPhi, kGamma, kSDiscrete, kDelta, 0.012, 0.28, true).gains),
        continuous_(PrSectorContinuousGains<T, 2>::from_design(kA, {0.0, 182.655}, {1.0, 0.33254395494250356},
                                                               Matrix<double, 2>{{{0.91, 0}, {0, 0.091}}}, 45.0, 0.28)
                        .gains),
        block_(BlockControlGains<T>::from_motor(kMotor, 0.001, 0.9, 0.9, 330.0, 1.9, BlockControlMode::kObserver).gains),
        observer_(FluxLoadObserverGains<T>::from_motor(kMotor, 0.001, 0.5, -0.5).gains),
        motor_(MotorDiscreteGains<T>::from_motor(kMotor, 0.001).gains,
               MotorState<T>{T(0), T(0.001), T(0.001), T(0), T(0), T(0)}),
        foc_(FieldOrientationGains<T>::from_motor(0.377, 0.4128, 10.1, 2.0, 1.0, 0.01).gains) {}

  /// `steps` more samples of the loop, folding every output and status into `h`. A loop run
  /// in pieces folds the same values as one run of the total length.
  void run(int steps, BitHash& h) noexcept {
    for (int end = k_ + steps; k_ < end; ++k_) {
      const T t = T(k_) * T(0.001);
      const auto d = discrete_.step({T(std::sin(t)), T(std::cos(3 * t))});
      const auto c = continuous_.step({T(std::cos(t)), T(std::sin(2 * t))});
      const auto& x = motor_.state();
      const auto& e = observer_.estimate();
      const auto b = block_.step({x.omega, x.i_alpha, x.i_beta, e.psi_hat_alpha, e.psi_hat_beta, e.TL_hat,
                                  {T(10), T(10), T(10)}, {T(0.2), T(0.2), T(0.2)}});
      const auto o = observer_.step(x.omega, x.i_alpha, x.i_beta);
      const auto m = motor_.step(b.u[0], b.u[1], T(0.5));
      const auto f = foc_.step(T(1), x.omega);
      const auto dq = park(Vec2<T>{x.i_alpha, x.i_beta}, f.theta_s);
      const auto ab = clarke(T(1), T(2), T(-3));
      h.add(d.u), h.add(d.s), h.add(d.status);
      h.add(c.u), h.add(c.status);
      h.add(b.u), h.add(b.u_eq), h.add(b.S), h.add(b.Im_hat_next), h.add(b.status);
      h.add(e.psi_hat_alpha), h.add(e.psi_hat_beta), h.add(e.TL_hat), h.add(o.status);
      h.add(x.omega), h.add(x.i_alpha), h.add(x.i_beta), h.add(m.status);
      h.add(f.iqs_ref), h.add(f.theta_s), h.add(f.status);
      h.add(dq), h.add(ab);
    }
  }
  /// `steps` more samples; the hash of their outputs alone.
  std::uint64_t run(int steps) noexcept {
    BitHash h;
    run(steps, h);
    return h.value();
  }

 private:
  static constexpr MotorParameters<double> kMotor{14, 0.4, 0.377, 10.1, 0.4128, 2, 0.01};
  static constexpr Matrix<double, 2> kPhi{{{1.0, 0.0099950016662500833}, {0.0, 0.99900049983337499}}};
  static constexpr Matrix<double, 2> kDelta{{{91.0, 0.0}, {0.0, 91.0}}};
  static constexpr Vector<double, 2> kGamma{0.0091297065109103129, 1.825637029348908969};
  static constexpr Vector<double, 2> kSDiscrete{10.0, 10.090214037486026};
  static constexpr Matrix<double, 2> kA{{{0, 1}, {0, -0.1}}};

  PrSectorDiscrete<T, 2> discrete_;
  PrSectorContinuous<T, 2> continuous_;
  BlockControl<T> block_;
  FluxLoadObserver<T> observer_;
  MotorDiscrete<T> motor_;
  FieldOrientation<T> foc_;
  int k_ = 0;  // samples run so far (the test signals' time index)
};

}  // namespace imsmc::production::test

#endif  // IMSMC_TESTS_PRODUCTION_ALL_CORES_LOOP_HPP
