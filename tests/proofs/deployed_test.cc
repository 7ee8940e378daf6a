// The deployed-gains glue (proofs/deployed.hpp): production Gains records built by the
// production builders for paper 2's Table 2 and paper 1's two continuous designs are certified
// (or refuted) exactly as the firmware would run them.
#include "imsmc/proofs/deployed.hpp"

#include <gtest/gtest.h>

#include "proofs/proof_test_helpers.hpp"

namespace imsmc::proofs {
namespace {

using test::find;

// Table 1 motor and Table 2 gains, as the production builders take them.
template <typename T>
std::vector<ObligationResult> table2_certificate(double l2) {
  const production::MotorParameters<double> motor{14.0, 0.4, 0.377, 10.1, 0.4128, 2.0, 0.01};
  const auto control = production::BlockControlGains<T>::from_motor(
      motor, 1e-3, 0.9, 0.9, 330.0, 1.9, production::BlockControlMode::kObserver);
  const auto observer = production::FluxLoadObserverGains<T>::from_motor(motor, 1e-3, 0.5, l2);
  EXPECT_EQ(control.status, production::Status::kOk);
  EXPECT_EQ(observer.status, production::Status::kOk);
  const Rational alpha_T =
      exact_alpha_T(exact_text("10.1"), exact_text("0.4128"), exact_text("0.001"));
  return prove_block_control(block_control_input(control.gains, observer.gains, alpha_T));
}

TEST(ProofDeployed, Table2GainsAreProvedForDoubleAndFloat) {
  for (const auto& results : {table2_certificate<double>(-0.5), table2_certificate<float>(-0.5)}) {
    ASSERT_EQ(results.size(), 7u);  // with block_control.saturated_reaching on the stored sigma/T
    for (const auto& r : results) EXPECT_EQ(r.status, Status::kProved) << to_json(r).dump(2);
  }
}

TEST(ProofDeployed, PositiveLoadGainIsRefutedOnTheJuryConditions) {
  const auto results = table2_certificate<double>(0.5);
  EXPECT_EQ(find(results, "observer.jury_19").status, Status::kRefuted);
  EXPECT_FALSE(all_proved(results));
}

TEST(ProofDeployed, ContinuousGainsOfPaper1) {
  // 45-digit designs of the reference vectors (tests/data/reference-vectors.jsonl):
  // Q = diag(1, 0.1): P and S = B^T P; Q = 100 I likewise.
  struct Case {
    Matrix Q, P;
    production::Vector<long double, 2> S;
    Status expected_gain;
  };
  const Matrix A = exact_matrix(std::vector<std::vector<std::string>>{{"0", "1"}, {"0", "-0.1"}});
  const Matrix B = exact_matrix(std::vector<std::vector<std::string>>{{"0"}, {"182.655"}});
  const std::vector<Case> cases = {
      {exact_matrix(std::vector<std::vector<std::string>>{{"1", "0"}, {"0", "0.1"}}),
       exact_matrix(std::vector<std::vector<std::string>>{
           {"0.333091435164780526858325968793324275199321874",
            "0.00547480222276970244449919246667214146888943637"},
           {"0.00547480222276970244449919246667214146888943637",
            "0.00182061238368784624901522569623967075115618477"}}),
       {1.0L, 0.332543954942503556613876049546657061052432930L},
       Status::kProved},
      {exact_matrix(std::vector<std::vector<std::string>>{{"100", "0"}, {"0", "100"}}),
       exact_matrix(std::vector<std::vector<std::string>>{
           {"100.054733193482649870733937071076828159095344",
            "0.0547480222276970244449919246667214146888943637"},
           {"0.0547480222276970244449919246667214146888943637",
            "0.0547749902226929896078888822526676827996093479"}}),
       {10.0L, 10.0049258391259880168289437878610156017626454L},
       Status::kRefuted}};
  const Rational r = exact_text("0.91");
  for (const Case& c : cases) {
    production::Matrix<long double, 2> Delta{};
    for (std::size_t i = 0; i < 2; ++i)
      for (std::size_t j = 0; j < 2; ++j) Delta[i][j] = to_long_double(r * c.Q(i, j));
    const auto built = production::PrSectorContinuousGains<double, 2>::from_design(
        production::Matrix<long double, 2>{{{0.0L, 1.0L}, {0.0L, -0.1L}}},
        production::Vector<long double, 2>{0.0L, 182.655L}, c.S, Delta, 45.0L, 0.28L);
    ASSERT_EQ(built.status, production::Status::kOk);
    // eps = 1e-6: the stored S, SB, Delta are double roundings (residual ~1e-14 against
    // eps lambda_min(R) >= 9e-9).
    const auto results = prove_continuous_sector(
        continuous_sector_input(built.gains, A, B, c.Q, r, Rational(45), c.P, exact_text("1e-6")));
    EXPECT_EQ(find(results, "pr_continuous.gain_hypothesis").status, c.expected_gain);
    // The stored G = (S A + 45 S)/SB: decreasing outside the inner sector only for diag(1, 0.1).
    EXPECT_EQ(find(results, "pr_continuous.active_decrease").status, c.expected_gain);
    for (const char* id : {"pr_continuous.P_positive_definite", "pr_continuous.Delta_psd_nonzero",
                           "pr_continuous.R_psd", "pr_continuous.sector_decrease"})
      EXPECT_EQ(find(results, id).status, Status::kProved) << to_json(find(results, id)).dump(2);
  }
}

}  // namespace
}  // namespace imsmc::proofs
