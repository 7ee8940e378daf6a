// The papers' configurations as the tests use them, written once: the Table 1 machine of paper 2
// (also paper 1's defaults) in exact decimals, at any reference scalar.
#ifndef IMSMC_TESTS_SUPPORT_PAPER_CONFIGS_HPP
#define IMSMC_TESTS_SUPPORT_PAPER_CONFIGS_HPP

#include <utility>

#include "imsmc/reference/numeric_io.hpp"
#include "imsmc/reference/specs.hpp"

namespace imsmc::test {

/// The decimal `s` parsed exactly at R's precision: the papers give their values as decimals.
template <typename R>
R dec(const char* s) {
  return reference::parse_scalar<R>(s);
}

/// Paper 2, Table 1 machine ([P2 (1)] parameters; [P1 defaults]): Rs = 14 Ohm, Ls = 0.4 H,
/// M = 0.377 H, Rr = 10.1 Ohm, Lr = 0.4128 H, np = 2, J = 0.01 kg m^2, viscous friction f [N m s/rad]
/// (paper 2: none; paper 1's defaults: 0.001), each parsed exactly at the scalar's precision.
template <typename R>
reference::MotorParams<R> table1_machine(const char* f = "0") {
  using P = reference::MotorParams<R>;
  const std::pair<R P::*, const char*> table1[] = {
      {&P::Rs, "14"}, {&P::Ls, "0.4"}, {&P::M, "0.377"}, {&P::Rr, "10.1"},
      {&P::Lr, "0.4128"}, {&P::np, "2"}, {&P::J, "0.01"}, {&P::f, f}};
  P m;
  for (const auto& [field, decimal] : table1) m.*field = reference::parse_scalar<R>(decimal);
  return m;
}

}  // namespace imsmc::test

#endif  // IMSMC_TESTS_SUPPORT_PAPER_CONFIGS_HPP
