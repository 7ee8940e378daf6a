// pil_motor_check --spec SPEC --trace CSV --scalar float|double: judges the discrete motor model
// ([P2 (4)]) of a target-in-the-loop trace of the full-state loop (pil/programs/motor_discrete.cc),
// which `imsmc check` does not: it has no trace kind for the motor. Row k of the block_control
// trace holds x_k, u_k, TL_k; row k+1 the x_{k+1} the target computed from them. Each transition
// is judged as `imsmc check` judges the paper-2 cores (oracle/src/check_paper2.cc): the reference
// step at Float128 at the row's exact inputs, tolerance 4 E + 2^-100 (1 + |y|) with E the
// running-error bound of the production's operation sequence (oracle paper2_budget.hpp,
// motor_budget). Prints a JSON report like check's; exit 0 no mismatch, 1 mismatches, 2 bad input.
#include <iostream>
#include <string>
#include <vector>

#include "imsmc/oracle/check/trace_check.hpp"
#include "imsmc/oracle/compare/compare.hpp"
#include "imsmc/oracle/deploy/core.hpp"
#include "imsmc/oracle/diff/diff_paper2.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/oracle/io/trace_csv.hpp"
#include "imsmc/reference/motor_paper2.hpp"

namespace {

using imsmc::oracle::Json;
using imsmc::oracle::Ref;

constexpr const char* kBasis = "4 x paper2_budget running error of the production sequence + 2^-100(1+|y|)";
const std::vector<std::string> kColumns = {"k",       "omega",  "psi_alpha", "psi_beta", "i_alpha",
                                           "i_beta",  "theta",  "TL",        "u_alpha",  "u_beta"};
const char* const kFields[6] = {"omega", "psi_alpha", "psi_beta", "i_alpha", "i_beta", "theta"};

template <typename F>
struct Row {
  std::uint64_t k = 0;
  std::size_t line = 0;
  F x[6]{}, ua{}, ub{}, load{};
};

template <typename F>
Row<F> read_row(const imsmc::oracle::TraceReader& reader, const imsmc::oracle::TraceRow& row,
                const std::vector<std::size_t>& col) {
  Row<F> r;
  r.k = row.k;
  r.line = row.line;
  for (int i = 0; i < 6; ++i) r.x[i] = imsmc::oracle::cell_value<F>(reader, row, col[1 + i]);
  r.load = imsmc::oracle::cell_value<F>(reader, row, col[7]);
  r.ua = imsmc::oracle::cell_value<F>(reader, row, col[8]);
  r.ub = imsmc::oracle::cell_value<F>(reader, row, col[9]);
  return r;
}

template <typename F>
int run(const Json& spec_json, const std::string& trace, const std::string& scalar) {
  namespace ref = imsmc::reference;
  const auto spec = imsmc::oracle::read_block_control_spec<Ref>(spec_json);
  const auto coef = imsmc::oracle::paper2_coefficients(spec_json);
  imsmc::oracle::TraceReader reader(trace);
  reader.require(kColumns);
  std::vector<std::size_t> col;
  for (const std::string& c : kColumns) col.push_back(reader.column(c));
  imsmc::oracle::TraceRow row;
  std::uint64_t transitions = 0, match = 0, mismatch = 0;
  double worst = 0;
  Json listed = Json::array();
  bool have_previous = false;
  Row<F> prev;
  while (reader.next(row)) {
    const Row<F> cur = read_row<F>(reader, row, col);
    if (have_previous && cur.k == prev.k + 1) {
      const ref::MotorState2<Ref> x{Ref(prev.x[0]), Ref(prev.x[1]), Ref(prev.x[2]),
                                    Ref(prev.x[3]), Ref(prev.x[4]), Ref(prev.x[5])};
      const auto y = ref::paper2_discrete_step(spec.motor, spec.T_s, x, ref::Voltage2<Ref>{Ref(prev.ua), Ref(prev.ub)},
                                               Ref(prev.load));
      const auto ev = imsmc::oracle::budget::motor_budget<F>(
          coef, {x.omega, x.psi_alpha, x.psi_beta, x.i_alpha, x.i_beta, x.theta}, Ref(prev.ua), Ref(prev.ub),
          Ref(prev.load));
      const Ref yv[6] = {y.omega, y.psi_alpha, y.psi_beta, y.i_alpha, y.i_beta, y.theta};
      bool ok = true;
      Json outputs = Json::object();
      for (int i = 0; i < 6; ++i) {
        const Ref tol = 4 * ev[i].e + ldexp(Ref(1) + abs(yv[i]), -100);
        const auto c = imsmc::oracle::check_output<F>(kFields[i], cur.x[i], yv[i], tol, kBasis);
        worst = std::max(worst, c.error_ulps);
        ok = ok && c.ok;
        outputs[kFields[i]] = c.to_json();
      }
      ++transitions;
      if (ok) {
        ++match;
      } else {
        ++mismatch;
        if (listed.size() < imsmc::oracle::kListedMismatches) {
          listed.push_back(Json{{"k", prev.k}, {"line", cur.line}, {"outputs", outputs}});
        }
      }
    }
    prev = cur;
    have_previous = true;
  }
  const Json report{{"trace", reader.name()},
                    {"scalar", scalar},
                    {"core", imsmc::oracle::core_name(imsmc::oracle::Core::kMotorDiscrete)},
                    {"rows", transitions},     {"match", match},       {"boundary", 0},
                    {"mismatch", mismatch},    {"max_error_ulps", worst}, {"mismatches", listed}};
  std::cout << report.dump(2) << "\n";
  return mismatch > 0 ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string spec, trace, scalar = "double";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    if (option == "--spec") spec = argv[i + 1];
    else if (option == "--trace") trace = argv[i + 1];
    else if (option == "--scalar") scalar = argv[i + 1];
    else spec.clear(), i = argc;
  }
  if (spec.empty() || trace.empty() || (scalar != "float" && scalar != "double") || argc % 2 == 0) {
    std::cerr << "usage: pil_motor_check --spec SPEC --trace CSV [--scalar float|double]\n";
    return 2;
  }
  try {
    const Json spec_json = imsmc::oracle::read_json_file(spec);
    return scalar == "float" ? run<float>(spec_json, trace, scalar) : run<double>(spec_json, trace, scalar);
  } catch (const std::exception& e) {
    std::cerr << "pil_motor_check: " << e.what() << "\n";
    return 2;
  }
}
