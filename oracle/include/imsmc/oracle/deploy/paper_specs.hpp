// The papers' default configurations as JSON spec texts (the same content as oracle/specs/*.json,
// compiled in so campaigns and evidence do not depend on the working directory).
#ifndef IMSMC_ORACLE_PAPER_SPECS_HPP
#define IMSMC_ORACLE_PAPER_SPECS_HPP

namespace imsmc::oracle {

/// Paper 1, continuous, Q = 100 I, K = 45 (violates K > K_min; [P1 (40)], [P1 defaults]).
inline constexpr const char* kPaper1ContinuousSpec =
    R"({"law": "pr_sector_continuous", "A": [["0", "1"], ["0", "-0.1"]], "B": [["0"], ["182.655"]],
        "Q": [["100", "0"], ["0", "100"]], "r": "0.91", "alpha": "0.28", "K": "45"})";
/// Paper 1, continuous, certified alternative Q = diag(1, 0.1), K = 45.
inline constexpr const char* kPaper1ContinuousCertifiedSpec =
    R"({"law": "pr_sector_continuous", "A": [["0", "1"], ["0", "-0.1"]], "B": [["0"], ["182.655"]],
        "Q": [["1", "0"], ["0", "0.1"]], "r": "0.91", "alpha": "0.28", "K": "45"})";
/// Paper 1, discrete, Ts = 0.01 s, Q = 100 I, r = 0.91, Kd = 0.012 ([P1 (47)]).
inline constexpr const char* kPaper1DiscreteSpec =
    R"({"law": "pr_sector_discrete", "A": [["0", "1"], ["0", "-0.1"]], "B": [["0"], ["182.655"]],
        "Ts": "0.01", "Q": [["100", "0"], ["0", "100"]], "r": "0.91", "Kd": "0.012"})";
/// Paper 2, Tables 1-2, full-state block control ([P2 steps], [P2 scenario]).
inline constexpr const char* kPaper2BlockControlSpec =
    R"({"law": "block_control",
        "motor": {"Rs": "14", "Ls": "0.4", "M": "0.377", "Rr": "10.1", "Lr": "0.4128", "np": "2", "J": "0.01"},
        "T": "0.001", "k1": "0.9", "k2": "0.9", "u0": "330", "g": "1.9", "l1": "0.5", "l2": "-0.5"})";

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_PAPER_SPECS_HPP
