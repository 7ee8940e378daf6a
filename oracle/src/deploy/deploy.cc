// deploy(): spec -> LawSpec (parsed once) -> design (reference, MpDyn) -> exact coefficients
// (the production builders' formulas, instantiated at MpDyn) -> Gains rounded once to F.
#include <map>
#include <mutex>
#include <utility>

#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/io/sha256.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/scalar.hpp"
#include "imsmc/reference/sector_design.hpp"

namespace imsmc::oracle {
namespace {

using reference::MpDyn;

// The exact value of one coefficient, as a record field: a scalar, a vector {n} or a matrix {n, n}
// (row-major), each value the exact rational of the MpDyn value the builder formed.
GainField field_of(const char* name, const MpDyn& v) { return GainField{name, {}, {reference::to_rational(v, name)}}; }

template <std::size_t N>
GainField field_of(const char* name, const production::Vector<MpDyn, N>& v) {
  GainField f{name, {N}, {}};
  for (const MpDyn& x : v) f.exact.push_back(reference::to_rational(x, name));
  return f;
}

template <std::size_t N>
GainField field_of(const char* name, const production::Matrix<MpDyn, N>& M) {
  GainField f{name, {N, N}, {}};
  for (const auto& row : M)
    for (const MpDyn& x : row) f.exact.push_back(reference::to_rational(x, name));
  return f;
}

// The record of exact Gains (every field through the Gains' own field list). A record the
// builder formed but whose validate() fails (k1 >= 1, say) is still the deployment: the proofs
// refute it, the cores report it. Only a sector builder's singular S Gamma or S B stops it
// before every field is formed. @throws NumericalError then.
template <typename G>
GainsRecord record_of(Core core, const char* type, std::size_t n, const production::BuildResult<G>& built) {
  const bool sector = core == Core::kPrSectorContinuous || core == Core::kPrSectorDiscrete;
  if (sector && built.status == production::Status::kSingularGain) {
    throw NumericalError(std::string("the ") + core_name(core) + " gains builder rejects this design: " +
                         production::to_string(built.status));
  }
  GainsRecord r{core, type, n, {}, false, ""};
  production::for_each_field(built.gains, [&](const char* name, const auto& member) {
    r.fields.push_back(field_of(name, member));
  });
  return r;
}

template <std::size_t N>
production::Vector<MpDyn, N> array_of_row(const reference::Mat<MpDyn>& v) {
  production::Vector<MpDyn, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = v(static_cast<Eigen::Index>(i));
  return out;
}

template <std::size_t N>
production::Matrix<MpDyn, N> array_of(const reference::Mat<MpDyn>& M) {
  production::Matrix<MpDyn, N> out{};
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) out[i][j] = M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  return out;
}

// [P1 (39)]: S, G = (S A + K S)/SB, SB, Delta, alpha, by PrSectorContinuousGains::from_design.
template <std::size_t N>
GainsRecord sector_record_n(const reference::ContinuousSectorDesign<MpDyn>& d) {
  using G = production::PrSectorContinuousGains<MpDyn, N>;
  const auto& s = d.spec;
  return record_of(Core::kPrSectorContinuous, "PrSectorContinuousGains", N,
                   G::template from_design<MpDyn, MpDyn>(array_of<N>(s.A), array_of_row<N>(s.B), array_of_row<N>(d.S),
                                                          array_of<N>(d.Delta), s.K, s.alpha));
}

// [P1 (47)]: S_d, F = S_d Phi/(S_d Gamma), S_d Gamma, K_d/|S_d Gamma|, Delta_d, alpha.
template <std::size_t N>
GainsRecord sector_record_n(const reference::DiscreteSectorDesign<MpDyn>& d) {
  using G = production::PrSectorDiscreteGains<MpDyn, N>;
  const auto& s = d.spec;
  GainsRecord r = record_of(
      Core::kPrSectorDiscrete, "PrSectorDiscreteGains", N,
      G::template from_design<MpDyn, MpDyn>(array_of<N>(d.Phi), array_of_row<N>(d.Gamma), array_of_row<N>(d.S),
                                             array_of<N>(d.Delta), s.Kd, s.alpha ? *s.alpha : MpDyn(0),
                                             s.alpha.has_value()));
  r.hysteresis = s.alpha.has_value();
  return r;
}

// The record of a sector design of runtime dimension n (1 <= n <= kMaxStateDimension).
template <typename Design, std::size_t... Ns>
GainsRecord sector_record(const Design& d, std::size_t n, std::index_sequence<Ns...>) {
  GainsRecord out;
  const bool found = ((n == Ns + 1 && (out = sector_record_n<Ns + 1>(d), true)) || ...);
  if (!found) throw NumericalError("state dimension " + std::to_string(n) + " outside the deployable range");
  return out;
}

production::MotorParameters<MpDyn> motor_of(const reference::MotorParams<MpDyn>& m) {
  return {m.Rs, m.Ls, m.M, m.Rr, m.Lr, m.np, m.J};
}

// [P2 (1)], [P2 (4)], [P2 (5)-(8)], [P2 (15)]: the three paper-2 records, by the builders of
// BlockControlGains, FluxLoadObserverGains and MotorDiscreteGains.
std::vector<GainsRecord> block_control_records(const reference::BlockControlSpec<MpDyn>& s) {
  const auto m = motor_of(s.motor);
  const bool observer = s.mode == reference::BlockControlMode::kObserver;
  GainsRecord block = record_of(
      Core::kBlockControl, "BlockControlGains", 0,
      production::BlockControlGains<MpDyn>::from_motor<MpDyn, MpDyn>(
          m, s.T_s, s.k1, s.k2, s.u0, s.g,
          observer ? production::BlockControlMode::kObserver : production::BlockControlMode::kFullState));
  block.mode = observer ? "kObserver" : "kFullState";
  return {block,
          record_of(Core::kFluxLoadObserver, "FluxLoadObserverGains", 0,
                    production::FluxLoadObserverGains<MpDyn>::from_motor<MpDyn, MpDyn>(m, s.T_s, s.l1, s.l2)),
          record_of(Core::kMotorDiscrete, "MotorDiscreteGains", 0,
                    production::MotorDiscreteGains<MpDyn>::from_motor<MpDyn, MpDyn>(m, s.T_s))};
}

}  // namespace

template <typename F>
DeployedGains<F> deployed_gains(const std::vector<GainsRecord>& records) {
  DeployedGains<F> g;
  for (const GainsRecord& r : records) {
    if (r.core == Core::kPrSectorContinuous && r.n == 2) g.pr_sector_continuous = continuous_sector_gains<F, 2>(r);
    if (r.core == Core::kPrSectorDiscrete && r.n == 2) g.pr_sector_discrete = discrete_sector_gains<F, 2>(r);
    if (r.core == Core::kBlockControl) g.block_control = block_control_gains<F>(r);
    if (r.core == Core::kFluxLoadObserver) g.flux_load_observer = flux_load_observer_gains<F>(r);
    if (r.core == Core::kMotorDiscrete) g.motor_discrete = motor_discrete_gains<F>(r);
  }
  return g;
}
template DeployedGains<float> deployed_gains<float>(const std::vector<GainsRecord>&);
template DeployedGains<double> deployed_gains<double>(const std::vector<GainsRecord>&);

const char* core_name(Core core) {
  switch (core) {
    case Core::kPrSectorContinuous: return "pr_sector_continuous";
    case Core::kPrSectorDiscrete: return "pr_sector_discrete";
    case Core::kBlockControl: return "block_control";
    case Core::kFluxLoadObserver: return "flux_load_observer";
    case Core::kMotorDiscrete: return "motor_discrete";
  }
  return "unknown";
}

std::optional<Core> core_from_name(const std::string& name) {
  for (Core c : kAllCores) {
    if (name == core_name(c)) return c;
  }
  return std::nullopt;
}

const GainsRecord* Deployment::find(Core core) const {
  for (const GainsRecord& r : records) {
    if (r.core == core) return &r;
  }
  return nullptr;
}

const GainsRecord& Deployment::record(Core core) const {
  if (const GainsRecord* r = find(core)) return *r;
  throw NumericalError(std::string("the deployment has no ") + core_name(core) + " gains");
}

template <>
const DeployedGains<float>& Deployment::gains<float>() const {
  return float_gains;
}
template <>
const DeployedGains<double>& Deployment::gains<double>() const {
  return double_gains;
}

LawDesign design_law(const LawSpec& spec) {
  if (const auto* c = std::get_if<reference::ContinuousSectorSpec<MpDyn>>(&spec)) return reference::design_continuous_sector(*c);
  if (const auto* s = std::get_if<reference::DiscreteSectorSpec<MpDyn>>(&spec)) return reference::design_discrete_sector(*s);
  const auto& b = std::get<reference::BlockControlSpec<MpDyn>>(spec);
  return BlockControlDesign{b, reference::paper2_constants(b.motor, b.T_s)};
}

Deployment deploy(const Json& spec, const std::string& spec_sha256, const std::string& path) {
  Deployment d;
  d.spec_sha256 = spec_sha256;
  d.law = read_law(spec, path);
  d.design = design_law(read_spec<MpDyn>(spec, path));
  constexpr auto kDims = std::make_index_sequence<kMaxStateDimension>{};
  if (const auto* c = std::get_if<reference::ContinuousSectorDesign<MpDyn>>(&d.design)) {
    d.records = {sector_record(*c, static_cast<std::size_t>(c->spec.A.rows()), kDims)};
  } else if (const auto* s = std::get_if<reference::DiscreteSectorDesign<MpDyn>>(&d.design)) {
    d.records = {sector_record(*s, static_cast<std::size_t>(s->spec.A.rows()), kDims)};
  } else {
    d.records = block_control_records(std::get<BlockControlDesign>(d.design).spec);
  }
  d.float_gains = deployed_gains<float>(d.records);
  d.double_gains = deployed_gains<double>(d.records);
  return d;
}

const Deployment& paper_deployment(const char* spec_text) {
  static std::mutex mutex;
  static std::map<const char*, Deployment> designed;  // keyed by the compiled-in text's address
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = designed.find(spec_text);
  if (it == designed.end()) {
    reference::ScopedDigits digits(50);
    it = designed.emplace(spec_text, deploy(parse_json_exact(spec_text), sha256_hex(spec_text))).first;
  }
  return it->second;
}

}  // namespace imsmc::oracle
