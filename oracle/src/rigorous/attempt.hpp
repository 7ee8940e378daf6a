// One evaluation of a law at one working precision (an Attempt), and the adaptive loop that
// repeats it at doubled precision until the width bound and the decisions are met. Private to
// the rigorous room.
#ifndef IMSMC_ORACLE_RIGOROUS_ATTEMPT_HPP
#define IMSMC_ORACLE_RIGOROUS_ATTEMPT_HPP

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "ball.hpp"
#include "imsmc/oracle/rigorous/deployed.hpp"
#include "imsmc/oracle/rigorous/enclosure.hpp"

namespace imsmc::oracle::rigorous {

struct BallOutput {
  std::string name;
  std::vector<Ball> values;
  bool vector = false;
  bool undecided_branch = false;
};

struct Attempt {
  std::vector<BallOutput> outputs;
  std::vector<EnclosedDecision> decisions;
  std::string region;

  void scalar(std::string name, const Ball& v, bool undecided_branch = false) {
    outputs.push_back(BallOutput{std::move(name), {v}, false, undecided_branch});
  }
  void pair(std::string name, const Ball& a, const Ball& b, bool undecided_branch = false) {
    outputs.push_back(BallOutput{std::move(name), {a, b}, true, undecided_branch});
  }
  void decision(std::string name, Decision d) { decisions.push_back(EnclosedDecision{std::move(name), d}); }
};

/// Every output off an undecided branch is narrow and every decision certain.
bool acceptable(const Attempt& a, long width_bits);

/// The intervals of an attempt.
EnclosedStep finish(const Attempt& a, long bits, int digits);

/// Runs attempt_at() at opt.start_bits, doubling up to opt.max_bits, and returns the first
/// acceptable attempt (or the one at the limit, with its undecided decisions).
template <typename AttemptAt>
EnclosedStep enclose_adaptively(const EncloseOptions& opt, AttemptAt attempt_at) {
  for (long bits = opt.start_bits;; bits = std::min(2 * bits, opt.max_bits)) {
    const PrecisionScope scope(bits);
    const Attempt a = attempt_at();
    if (bits >= opt.max_bits || acceptable(a, opt.width_bits)) return finish(a, bits, opt.digits);
  }
}

/// The deployed coefficient `name` (entry k) as an exact ball.
inline Ball coefficient(const DeployedCoefficients& g, const std::string& name, std::size_t k = 0) {
  return Ball(g.at(name, k));
}

}  // namespace imsmc::oracle::rigorous

#endif  // IMSMC_ORACLE_RIGOROUS_ATTEMPT_HPP
