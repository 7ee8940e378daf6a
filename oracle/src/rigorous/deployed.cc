// The adapter onto the deploy room: a spec's deployment (deploy: its exact records) -> the coefficients one core
// holds, each rounded once to the scalar (deploy's own rounding, so they are the very values
// `imsmc design --emit-gains` writes). Every use of the deployment API is in this file.
#include "imsmc/oracle/rigorous/deployed.hpp"

#include <memory>
#include <mutex>
#include <utility>

#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle::rigorous {
namespace {

double rounded(const reference::Rational& q, GainsScalar scalar, const std::string& field) {
  // A float value is exactly a double, so storing it as one loses nothing.
  return scalar == GainsScalar::kFloat ? static_cast<double>(reference::from_rational<float>(q, field))
                                       : reference::from_rational<double>(q, field);
}

DeployedCoefficients convert(const GainsRecord& r, GainsScalar scalar) {
  DeployedCoefficients d;
  d.core = r.core;
  d.scalar = scalar;
  d.n = r.n;
  d.hysteresis = r.hysteresis;
  d.observer_mode = r.mode == "kObserver";
  for (const GainField& f : r.fields) {
    std::vector<double>& v = d.values[f.name];
    for (const reference::Rational& q : f.exact) v.push_back(rounded(q, scalar, d.name() + "." + f.name));
  }
  return d;
}

}  // namespace

double DeployedCoefficients::at(const std::string& name, std::size_t k) const {
  const auto it = values.find(name);
  if (it == values.end() || k >= it->second.size()) {
    throw InputError("missing_field", this->name() + "." + name, "deployed gains lack this coefficient");
  }
  return it->second[k];
}

std::string DeployedCoefficients::name() const { return core_name(core); }

DeployedCoefficients deployed_coefficients(const Json& spec, const std::string& path, GainsScalar scalar, Core core) {
  // A step op is typically called many times with one spec; the design costs far more than the
  // enclosure. Bounded, mutex-guarded (eval ops may run on worker threads).
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const Deployment>> cache;
  const std::string key = std::to_string(reference::MpDyn::default_precision()) + ":" + spec.dump();
  std::shared_ptr<const Deployment> deployment;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = cache.find(key); it != cache.end()) deployment = it->second;
  }
  if (!deployment) {
    deployment = std::make_shared<const Deployment>(deploy(spec, /*spec_sha256=*/"", path));
    const std::lock_guard<std::mutex> lock(mutex);
    if (cache.size() >= 16) cache.clear();
    cache.emplace(key, deployment);
  }
  if (const GainsRecord* r = deployment->find(core)) return convert(*r, scalar);
  throw InputError("wrong_law", path.empty() ? "law" : path + ".law",
                   std::string("this op needs a spec whose deployment has a ") + core_name(core) + " core");
}

DeployedCoefficients deployed_coefficients(const GainsRecord& record, GainsScalar scalar) {
  return convert(record, scalar);
}

GainsScalar read_gains_scalar(const Json& j, const std::string& field) {
  if (j.is_string()) {
    const std::string& s = j.get_ref<const std::string&>();
    if (s == "float") return GainsScalar::kFloat;
    if (s == "double") return GainsScalar::kDouble;
  }
  throw InputError("invalid_value", field, "expected \"float\" or \"double\" (the scalar of the deployed gains)");
}

}  // namespace imsmc::oracle::rigorous
