// A value-semantics wrapper of Arb's arb_t (a ball: midpoint +- radius that contains the exact
// real number), with the arithmetic the deployed laws use at a working precision set per thread
// by a PrecisionScope. Private to the rigorous room: nothing outside it sees Arb.
#ifndef IMSMC_ORACLE_RIGOROUS_BALL_HPP
#define IMSMC_ORACLE_RIGOROUS_BALL_HPP

#include <arb.h>

#include "imsmc/oracle/rigorous/enclosure.hpp"

namespace imsmc::oracle::rigorous {

/// The working precision of Ball arithmetic on this thread [bits]; ARF_PREC_EXACT computes
/// sums, differences and products exactly (the operands' dyadic values, no rounding).
slong working_precision() noexcept;

/// Sets the working precision for its lifetime (restores the previous one on exit).
class PrecisionScope {
 public:
  explicit PrecisionScope(slong bits) noexcept;
  ~PrecisionScope();
  PrecisionScope(const PrecisionScope&) = delete;
  PrecisionScope& operator=(const PrecisionScope&) = delete;

 private:
  slong previous_;
};

class Ball {
 public:
  Ball() noexcept { arb_init(v_); }
  /// The exact value of a double (every finite double is dyadic: radius 0).
  explicit Ball(double d) noexcept {
    arb_init(v_);
    arb_set_d(v_, d);
  }
  Ball(const Ball& o) noexcept {
    arb_init(v_);
    arb_set(v_, o.v_);
  }
  Ball& operator=(const Ball& o) noexcept {
    if (this != &o) arb_set(v_, o.v_);
    return *this;
  }
  ~Ball() { arb_clear(v_); }

  arb_ptr get() noexcept { return v_; }
  arb_srcptr get() const noexcept { return v_; }

 private:
  arb_t v_;
};

Ball operator+(const Ball& a, const Ball& b);
Ball operator-(const Ball& a, const Ball& b);
Ball operator*(const Ball& a, const Ball& b);
Ball operator/(const Ball& a, const Ball& b);
Ball operator-(const Ball& a);

/// sqrt of the nonnegative part of a (0 for a ball at or below 0).
Ball sqrt_pos(const Ball& a);
/// cos and sin of an angle [rad], each rigorously enclosed.
void sin_cos(const Ball& angle, Ball& s, Ball& c);
/// A ball containing both a and b (the value of an undecided branch).
Ball hull(const Ball& a, const Ball& b);

/// The sign of the exact real a ball encloses, as far as the ball tells it.
enum class Sign { kNegative, kZero, kPositive, kUnknown };
/// kZero only for an exact zero (radius 0): a tie the caller decides as the law states.
Sign sign_of(const Ball& a);
/// The decision "value > 0" (strict) or ">= 0" (`tie_is_true`) from a sign.
Decision decide(Sign s, bool tie_is_true);

/// 2 radius <= 2^-bits max(1, |midpoint|) (the width test of the adaptive loop).
bool narrow(const Ball& a, slong bits);

/// The ball's exact bounds as an Interval (decimal texts rounded outward, `digits` digits).
Interval to_interval(const Ball& a, int digits);

}  // namespace imsmc::oracle::rigorous

#endif  // IMSMC_ORACLE_RIGOROUS_BALL_HPP
