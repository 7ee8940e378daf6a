// Eval ops of the laws module (docs/cli.md `imsmc eval`, field names binding):
//   pr_sector_discrete.step, pr_sector_continuous.step, block_control.step,
//   flux_load_observer.step. Every op evaluates the reference at MpDyn (the --digits precision).
#include <map>
#include <mutex>
#include <string>

#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/reference/block_control.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/observers.hpp"
#include "imsmc/reference/pr_sector_laws.hpp"
#include "imsmc/reference/sector_design.hpp"

namespace imsmc::oracle {
namespace {

using reference::MpDyn;

void require_law(const Json& spec, Law expected) {
  const Law law = read_law(spec, "spec");
  if (law != expected) {
    throw InputError("wrong_law", "spec.law",
                     std::string("this op takes a ") + law_name(expected) + " spec, got " + law_name(law));
  }
}

/// Designs keyed by (precision, spec text): a step op is typically called many times with one
/// spec (differential campaigns, trace checks), and the design (CARE/DARE at working precision)
/// costs far more than the step. Bounded, mutex-guarded (ops may be called from worker threads).
template <typename Design>
class DesignCache {
 public:
  template <typename MakeDesign>
  Design get(const Json& spec, MakeDesign make) {
    const std::string key = std::to_string(MpDyn::default_precision()) + ":" + spec.dump();
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (const auto it = cache_.find(key); it != cache_.end()) return it->second;
    }
    Design design = make();
    const std::lock_guard<std::mutex> lock(mutex_);
    if (cache_.size() >= kMaxEntries) cache_.clear();
    cache_.emplace(key, design);
    return design;
  }

 private:
  static constexpr std::size_t kMaxEntries = 32;
  std::mutex mutex_;
  std::map<std::string, Design> cache_;
};

reference::ContinuousSectorDesign<MpDyn> continuous_design(const Json& spec) {
  static DesignCache<reference::ContinuousSectorDesign<MpDyn>> cache;
  return cache.get(spec, [&] {
    require_law(spec, Law::kPrSectorContinuous);
    return reference::design_continuous_sector(read_continuous_sector_spec<MpDyn>(spec, "spec"));
  });
}

reference::DiscreteSectorDesign<MpDyn> discrete_design(const Json& spec) {
  static DesignCache<reference::DiscreteSectorDesign<MpDyn>> cache;
  return cache.get(spec, [&] {
    require_law(spec, Law::kPrSectorDiscrete);
    return reference::design_discrete_sector(read_discrete_sector_spec<MpDyn>(spec, "spec"));
  });
}

reference::BlockControlSpec<MpDyn> block_spec(const Json& spec) {
  require_law(spec, Law::kBlockControl);
  return read_block_control_spec<MpDyn>(spec, "spec");
}

reference::AlphaBetaVec<MpDyn> read_pair(const Json& j, const std::string& field) {
  const reference::Vec<MpDyn> v = read_vector<MpDyn>(j, field);
  if (v.size() != 2) {
    throw InputError("wrong_dimension", field, "expected 2 entries [alpha, beta], got " + std::to_string(v.size()));
  }
  return reference::AlphaBetaVec<MpDyn>(v(0), v(1));
}

std::array<MpDyn, 3> read_three(const Json& j, const std::string& field) {
  const reference::Vec<MpDyn> v = read_vector<MpDyn>(j, field);
  if (v.size() != 3) {
    throw InputError("wrong_dimension", field, "expected 3 samples [k, k+1, k+2], got " + std::to_string(v.size()));
  }
  return {v(0), v(1), v(2)};
}

Json discrete_step(const Json& request) {
  reject_unknown_fields(request, {"op", "id", "spec", "x", "sigma_prev"}, "");
  const auto design = discrete_design(require(request, "spec"));
  const auto x = read_vector<MpDyn>(require(request, "x"), "x");
  // sigma_prev exists only with the optional inner-sector hysteresis (spec.alpha): the printed
  // law has no memory, so a sigma_prev there would be silently meaningless.
  int sigma_prev = 0;
  const Json* sp = optional(request, "sigma_prev");
  if (design.spec.alpha) {
    if (sp == nullptr) {
      throw InputError("missing_field", "sigma_prev",
                       "spec.alpha selects the inner-sector hysteresis, whose step needs the previous sigma (0/1)");
    }
    sigma_prev = read_flag(*sp, "sigma_prev");
  } else if (sp != nullptr) {
    throw InputError("unexpected_field", "sigma_prev",
                     "the printed discrete law has no hysteresis; sigma_prev needs spec.alpha");
  }
  const auto step = reference::pr_sector_discrete_step(design, x, sigma_prev);
  Json out{{"u", write_scalar(step.u)},
           {"s", write_scalar(step.s)},
           {"delta", write_scalar(step.delta)},
           {"in_sector", step.in_sector}};
  if (design.spec.alpha) out["sigma"] = step.sigma;
  return out;
}

Json continuous_step(const Json& request) {
  reject_unknown_fields(request, {"op", "id", "spec", "x", "sigma_prev"}, "");
  const auto design = continuous_design(require(request, "spec"));
  const auto x = read_vector<MpDyn>(require(request, "x"), "x");
  const int sigma_prev = read_flag(require(request, "sigma_prev"), "sigma_prev");
  const auto step = reference::pr_sector_continuous_step(design, x, sigma_prev);
  return Json{{"u", write_scalar(step.u)},
              {"sigma", step.sigma},
              {"s", write_scalar(step.s)},
              {"delta", write_scalar(step.delta)},
              {"region", reference::sector_region_name(step.region)}};
}

Json block_step(const Json& request) {
  reject_unknown_fields(request, {"op", "id", "spec", "x", "TL", "Im_hat", "refs"}, "");
  const auto spec = block_spec(require(request, "spec"));
  const Json& x = require(request, "x");
  reject_unknown_fields(x, {"omega", "psi_alpha", "psi_beta", "i_alpha", "i_beta", "theta"}, "x");
  reference::BlockControlInput<MpDyn> in;
  in.omega = read_scalar<MpDyn>(require(x, "omega", "x"), "x.omega");
  in.psi = reference::AlphaBetaVec<MpDyn>(read_scalar<MpDyn>(require(x, "psi_alpha", "x"), "x.psi_alpha"),
                                          read_scalar<MpDyn>(require(x, "psi_beta", "x"), "x.psi_beta"));
  in.i = reference::AlphaBetaVec<MpDyn>(read_scalar<MpDyn>(require(x, "i_alpha", "x"), "x.i_alpha"),
                                        read_scalar<MpDyn>(require(x, "i_beta", "x"), "x.i_beta"));
  (void)read_scalar<MpDyn>(require(x, "theta", "x"), "x.theta");  // part of the state; the law does not use it
  in.TL = read_scalar<MpDyn>(require(request, "TL"), "TL");
  in.Im_hat = read_scalar<MpDyn>(require(request, "Im_hat"), "Im_hat");
  const Json& refs_j = require(request, "refs");
  reject_unknown_fields(refs_j, {"omega_r", "psi_r"}, "refs");
  reference::BlockControlRefs<MpDyn> refs;
  refs.omega_r = read_three(require(refs_j, "omega_r", "refs"), "refs.omega_r");
  refs.psi_r = read_three(require(refs_j, "psi_r", "refs"), "refs.psi_r");
  const auto step = reference::block_control_step(spec, in, refs);
  return Json{{"u", write_vector(step.u)},
              {"u_eq", write_vector(step.u_eq)},
              {"saturated", step.saturated},
              {"Im_hat_next", write_scalar(step.Im_hat_next)},
              {"S", write_vector(step.S)}};
}

Json observer_step(const Json& request) {
  reject_unknown_fields(request, {"op", "id", "spec", "omega", "i", "u", "omega_hat", "TL_hat", "psi_hat"}, "");
  const auto spec = block_spec(require(request, "spec"));
  const MpDyn omega = read_scalar<MpDyn>(require(request, "omega"), "omega");
  const auto i = read_pair(require(request, "i"), "i");
  // The applied voltage is part of the request (what a controller has at hand) but does not enter
  // observer (15); it is still read, so that a malformed u is reported rather than ignored.
  const Json& u = require(request, "u");
  reject_unknown_fields(u, {"u_alpha", "u_beta"}, "u");
  (void)read_scalar<MpDyn>(require(u, "u_alpha", "u"), "u.u_alpha");
  (void)read_scalar<MpDyn>(require(u, "u_beta", "u"), "u.u_beta");
  reference::FluxLoadEstimate<MpDyn> est;
  est.omega_hat = read_scalar<MpDyn>(require(request, "omega_hat"), "omega_hat");
  est.TL_hat = read_scalar<MpDyn>(require(request, "TL_hat"), "TL_hat");
  est.psi_hat = read_pair(require(request, "psi_hat"), "psi_hat");
  const auto c = reference::paper2_constants(spec.motor, spec.T_s);
  const auto next = reference::flux_load_observer_step(spec, c, omega, i, est);
  return Json{{"omega_hat", write_scalar(next.omega_hat)},
              {"TL_hat", write_scalar(next.TL_hat)},
              {"psi_hat", write_vector(next.psi_hat)}};
}

}  // namespace

void register_law_ops(EvalRegistry& registry) {
  registry["pr_sector_discrete.step"] = with_enclosure("pr_sector_discrete.step", discrete_step);
  registry["pr_sector_continuous.step"] = with_enclosure("pr_sector_continuous.step", continuous_step);
  registry["block_control.step"] = with_enclosure("block_control.step", block_step);
  registry["flux_load_observer.step"] = with_enclosure("flux_load_observer.step", observer_step);
}

}  // namespace imsmc::oracle
