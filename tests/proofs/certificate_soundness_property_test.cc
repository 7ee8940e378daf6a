// Property "certificate soundness": a re-check never reports all-proved for a certificate whose
// claims do not all hold. The certificates are the ones the tool emits for the four default
// configurations at both scalars; each case applies one random mutation (delete, duplicate or
// rename an obligation; flip a status or all_proved; perturb a number of the inputs or of a
// witness; delete any field; relabel law, scalar or kind).
//
// Independent oracle for "the claims hold": the mutated certificate equals an all-proved
// original, or the prover, run afresh on the inputs the mutated certificate carries (its own
// search and kernel, not the re-check's path), proves exactly the law's obligation set with the
// margin of the certificate's scalar.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "imsmc/oracle/cli/commands.hpp"
#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/prove/prove.hpp"
#include "imsmc/proofs/certificate_json.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::proofs {
namespace {

using Json = nlohmann::json;

const std::vector<Json>& emitted_certificates() {
  static const std::vector<Json> certificates = [] {
    reference::ScopedDigits digits(oracle::kDefaultDigits);
    std::vector<Json> out;
    for (const char* spec : {oracle::kPaper1ContinuousSpec, oracle::kPaper1ContinuousCertifiedSpec,
                             oracle::kPaper1DiscreteSpec, oracle::kPaper2BlockControlSpec})
      for (const char* scalar : {"float", "double"})
        out.push_back(oracle::prove_certificate(oracle::parse_json_exact(spec), std::string(64, '0'), scalar));
    return out;
  }();
  return certificates;
}

// JSON pointers of every leaf string that is an exact number, and of every object member.
void collect(const Json& j, const Json::json_pointer& at, std::vector<Json::json_pointer>& numbers,
             std::vector<Json::json_pointer>& members) {
  if (j.is_string()) {
    try {
      (void)exact_text(j.get<std::string>());
      numbers.push_back(at);
    } catch (const InputError&) {
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) collect(j[i], at / i, numbers, members);
  } else if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      members.push_back(at / key);
      collect(value, at / key, numbers, members);
    }
  }
}

Json mutate(Json c) {
  Json& list = c["obligations"];
  const std::size_t i = *rc::gen::inRange<std::size_t>(0, list.size());
  switch (*rc::gen::inRange(0, 8)) {
    case 0:
      list.erase(i);
      break;
    case 1:
      list.push_back(list[i]);
      break;
    case 2:
      list[i]["id"] = list[*rc::gen::inRange<std::size_t>(0, list.size())]["id"];
      break;
    case 3:
      list[i]["status"] = *rc::gen::element<std::string>("proved", "refuted", "unknown");
      break;
    case 4:
      c["all_proved"] = !c["all_proved"].get<bool>();
      break;
    case 5: {
      std::vector<Json::json_pointer> numbers, members;
      collect(c, Json::json_pointer(), numbers, members);
      const Json::json_pointer at = *rc::gen::elementOf(numbers);
      const Rational v = exact_text(c[at].get<std::string>());
      const Rational factor = *rc::gen::element(Rational(-1), Rational(0), Rational(1001, 1000),
                                                Rational(999, 1000), Rational(2), Rational(1, 2));
      c[at] = to_string(v * factor);
      break;
    }
    case 6: {
      std::vector<Json::json_pointer> numbers, members;
      collect(c, Json::json_pointer(), numbers, members);
      const Json::json_pointer at = *rc::gen::elementOf(members);
      c[at.parent_pointer()].erase(at.back());
      break;
    }
    default: {
      const std::string field = *rc::gen::element<std::string>("/law", "/scalar", "/inputs/kind");
      c[Json::json_pointer(field)] =
          *rc::gen::element<std::string>("block_control", "pr_sector_continuous", "pr_sector_discrete", "float",
                                         "double");
      break;
    }
  }
  return c;
}

// The independent oracle: prove the carried inputs afresh.
bool claims_hold(const Json& c) {
  try {
    const std::string kind = c.at("inputs").at("kind");
    if (c.at("law") != kind) return false;
    const Rational eps = margin_for_scalar(c.at("scalar"));
    std::vector<ObligationResult> results;
    if (kind == "block_control") {
      BlockControlCertificateInput in = block_control_inputs_from_json(c["inputs"]);
      in.alpha_T = *in.Rr / *in.Lr * *in.T;
      results = prove_block_control(in);
    } else if (kind == "pr_sector_continuous") {
      const ContinuousSectorCertificateInput in = continuous_sector_inputs_from_json(c["inputs"]);
      if (in.eps != eps) return false;
      results = prove_continuous_sector(in);
    } else {
      const DiscreteSectorCertificateInput in = discrete_sector_inputs_from_json(c["inputs"]);
      if (in.eps != eps) return false;
      results = prove_discrete_sector(in);
    }
    std::vector<std::string> ids;
    for (const ObligationResult& r : results) ids.push_back(r.id);
    return all_proved(results) && ids == obligation_ids(kind);
  } catch (const std::exception&) {
    return false;
  }
}

TEST(CertificateSoundness, EveryEmittedCertificateRechecks) {
  for (const Json& c : emitted_certificates()) {
    const RecheckReport report = recheck_certificate(c);
    EXPECT_TRUE(report.ok()) << c["law"] << " " << c["scalar"];
  }
}

RC_GTEST_PROP(CertificateSoundness, RecheckNeverAcceptsAnAllProvedClaimThatDoesNotHold, ()) {
  const std::vector<Json>& certificates = emitted_certificates();
  const std::size_t k = *rc::gen::inRange<std::size_t>(0, certificates.size());
  const Json& original = certificates[k];
  const Json mutated = mutate(original);
  bool accepted = false;
  try {
    accepted = recheck_certificate(mutated).ok() && mutated.at("all_proved").get<bool>();
  } catch (const InputError&) {
    accepted = false;  // malformed: rejected with exit 2
  }
  RC_TAG(mutated == original ? "unchanged" : accepted ? "accepted" : "rejected");
  if (accepted) {
    RC_ASSERT((mutated == original && original["all_proved"].get<bool>()) || claims_hold(mutated));
  }
}

}  // namespace
}  // namespace imsmc::proofs
