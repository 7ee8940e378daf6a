// Block control ([P2 steps]) and the flux/load observer ([P2 (15)]) against the independent
// reference vectors (tests/data/reference-vectors.jsonl, 60-digit mpmath transcription made
// outside the project), called directly at Mp50 with the specs parsed from the vectors.
// Tolerance: the vectors' stated 1e-30. Mp50 carries ~50 digits; the worst amplification in the
// law is the division by |Psi|^2 (>= 0.1 Wb^2 here) and the (sigma/T) x2d - phi cancellation
// (|u_eq| ~ 1e2 from terms ~ 1e4 on the saturated vector), together < 1e6, so errors stay < 1e-40.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/reference/block_control.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/observers.hpp"
#include "law_vectors.hpp"

namespace imsmc::test::laws {
namespace {

using reference::AlphaBetaVec;
using reference::Mp50;

TEST(BlockControlVectors, MatchEveryVector) {
  const reference::ScopedDigits digits(50);
  const auto vectors = load_vectors("block_control.step");
  ASSERT_EQ(vectors.size(), 4u);
  int saturated = 0, observer_mode = 0;
  for (const auto& v : vectors) {
    const auto r = read_block_control_request<Mp50>(v.request);
    const auto step = reference::block_control_step(r.spec, r.in, r.refs);
    expect_fields_match(block_control_outputs(step), v.expected, v.tolerance, "line " + std::to_string(v.line_number));
    saturated += step.saturated ? 1 : 0;
    observer_mode += r.spec.mode == reference::BlockControlMode::kObserver ? 1 : 0;
  }
  EXPECT_EQ(saturated, 1);      // the vectors cover both branches of step 16 ...
  EXPECT_EQ(observer_mode, 1);  // ... and both modes of step 5
}

TEST(FluxLoadObserverVectors, MatchEveryVector) {
  const reference::ScopedDigits digits(50);
  const auto vectors = load_vectors("flux_load_observer.step");
  ASSERT_EQ(vectors.size(), 3u);
  for (const auto& v : vectors) {
    expect_fields_match(flux_load_observer_outputs<Mp50>(v.request), v.expected, v.tolerance,
                        "line " + std::to_string(v.line_number));
  }
}

// [P2 (10)-(11)] settles B-bar_1 = W(Psi_{k+1})^{-1} diag(c1, c2)^{-1}; the paper prints
// diag(c1, c2) W(Psi_{k+1})^{-1}. The independent vectors side with the resolution: the printed
// order, rebuilt here from the law's own intermediates, misses the expected u_eq by far more
// than any rounding (the two matrices do not commute; c1/c2 = 15.2).
TEST(BlockControlVectors, PrintedBbar1OrderContradictsTheVectors) {
  const reference::ScopedDigits digits(50);
  const auto v = load_vectors("block_control.step").front();  // full state, not saturated
  const auto r = read_block_control_request<Mp50>(v.request);
  const auto& spec = r.spec;
  const auto c = reference::paper2_constants(spec.motor, spec.T_s);
  const auto step = reference::block_control_step(spec, c, r.in, r.refs);
  const Eigen::Matrix<Mp50, 2, 2> D = AlphaBetaVec<Mp50>(c.c1, c.c2).asDiagonal();
  const Eigen::Matrix<Mp50, 2, 2> W1 = reference::block_W(step.psi_next);
  const AlphaBetaVec<Mp50> rhs = D * W1 * step.x2d_next;  // = -f1bar + K1 z1_{k+1}
  const AlphaBetaVec<Mp50> printed = D * W1.inverse() * rhs;
  const AlphaBetaVec<Mp50> u_eq_printed = c.sigma / spec.T_s * (printed - step.phi);
  const auto expected = oracle::read_vector<Mp50>(v.expected.at("u_eq"), "u_eq");
  const AlphaBetaVec<Mp50> e(expected(0), expected(1));
  EXPECT_GT((u_eq_printed - e).norm() / e.norm(), Mp50("0.01"));
  EXPECT_LT((step.u_eq - e).norm() / e.norm(), Mp50("1e-30"));
}

TEST(BlockControl, ZeroFluxIsAnInputError) {
  const auto spec = [] {
    reference::BlockControlSpec<double> s;
    s.motor = {14, 0.4, 0.377, 10.1, 0.4128, 2, 0.01};
    s.T_s = 1e-3;
    s.k1 = s.k2 = 0.9;
    s.u0 = 330;
    s.g = 1.9;
    s.l1 = 0.5;
    s.l2 = -0.5;
    return s;
  }();
  const reference::BlockControlInput<double> in{10.0, {0.0, 0.0}, {1.0, 2.0}, 0.0, 0.0};
  const reference::BlockControlRefs<double> refs{{10, 10, 10}, {0.2, 0.2, 0.2}};
  EXPECT_THROW(reference::block_control_step(spec, in, refs), ::imsmc::InputError);
}

}  // namespace
}  // namespace imsmc::test::laws
