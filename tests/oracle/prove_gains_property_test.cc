// Property of `prove --gains` (in process): moving any one entry of the tool's own deployment
// by k units in the last place, away from 0, gives exactly one non-proved consistency
// obligation, deployed.<core>.<field> of that entry, refuted when k >= 2 (at least 1.5 ulp from
// the exact value, which the rounding put within half an ulp); k = 0 proves everything. The
// certificate is always a faithful record: the kernel re-checks it.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstdlib>

#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/oracle/prove/prove.hpp"
#include "imsmc/proofs/certificate_json.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::oracle {
namespace {

template <typename F>
std::string moved_hex(const std::string& hex, int k) {
  F v = static_cast<F>(std::strtod(hex.c_str(), nullptr));  // exact: the hex is an F
  const F away = std::signbit(v) ? -INFINITY : INFINITY;
  for (int i = 0; i < k; ++i) v = std::nextafter(v, away);
  return reference::to_hex(v);
}

RC_GTEST_PROP(ProveGainsProperty, OneMovedEntryIsTheOnlyOneNotProved, ()) {
  const char* specs[] = {kPaper2BlockControlSpec, kPaper1DiscreteSpec, kPaper1ContinuousCertifiedSpec};
  const char* spec_text = specs[*rc::gen::inRange(0, 3)];
  const std::string scalar = *rc::gen::element(std::string("double"), std::string("float"));
  const int k = *rc::gen::inRange(0, 7);
  reference::ScopedDigits digits(kDefaultDigits);
  const Json spec = parse_json_exact(spec_text);
  const auto records = deploy(spec, "").records;
  Json gains = gains_json(records, scalar, "");
  const std::size_t r = *rc::gen::inRange<std::size_t>(0, records.size());
  const GainField& f = records[r].fields[*rc::gen::inRange<std::size_t>(0, records[r].fields.size())];
  const std::size_t i = *rc::gen::inRange<std::size_t>(0, f.exact.size());
  Json& record = gains["gains"][r];
  Json& entry = f.shape.empty() ? record["fields"][f.name] : record["fields"][f.name]["values"][i];
  entry = scalar == "float" ? moved_hex<float>(entry.get<std::string>(), k) : moved_hex<double>(entry.get<std::string>(), k);
  record.erase("decimal");

  const Json cert = prove_gains_certificate(spec, "", gains, "", scalar);
  const std::string moved_id = "deployed." + std::string(core_name(records[r].core)) + "." + f.name;
  for (const Json& o : cert["obligations"]) {
    const std::string id = o["id"];
    if (id.rfind("deployed.", 0) != 0) continue;
    if (id != moved_id || k == 0) {
      RC_ASSERT(o["status"] == "proved");
    } else if (k >= 2) {
      RC_ASSERT(o["status"] == "refuted");
    } else {
      RC_ASSERT(o["status"] != "unknown");  // 0.5 to 1.5 ulp away: decided either way
    }
  }
  RC_ASSERT(proofs::recheck_certificate(cert).ok());
}

}  // namespace
}  // namespace imsmc::oracle
