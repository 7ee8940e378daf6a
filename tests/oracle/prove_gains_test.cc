// `imsmc prove SPEC --gains GAINS.json`: the coefficients a user deploys are certified. The
// tool's own --emit-gains output proves; a field moved by 2 ulp, the printed-M torque factor
// ([P2 errata 1]) and a stale T are refuted naming the coefficient; malformed files exit 2
// naming the field; certificates re-check and tampered ones do not. Expected verdicts follow
// from which field each test changes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/deploy/paper_specs.hpp"
#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/oracle/io/spec_io.hpp"
#include "imsmc/oracle/prove/prove.hpp"
#include "imsmc/proofs/certificate_json.hpp"
#include "imsmc/proofs/deployed_gains.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/scalar.hpp"
#include "support/run_command.hpp"

namespace imsmc::oracle {
namespace {

using proofs::Rational;

struct CliRun {
  int exit_code;
  Json out;
  std::string err;
};

class ProveGains : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("prove-gains"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    test::write_text(dir_ + "/" + name, text);
    return dir_ + "/" + name;
  }
  // The tool's own deployment of `spec` (imsmc design --emit-gains).
  Json emitted(const std::string& spec, const char* scalar = "double") {
    const std::string s = write("emit-spec.json", spec), g = dir_ + "/emitted.json";
    const auto r = test::run_imsmc({"design", s, "--scalar", scalar, "--emit-gains", g});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return parse_json_exact(test::read_text(g));
  }
  CliRun run(const std::vector<std::string>& args) {
    const auto r = test::run_imsmc(args);
    Json out;
    try {
      out = Json::parse(r.out);
    } catch (const std::exception&) {
      ADD_FAILURE() << "stdout is not JSON: " << r.out.substr(0, 500) << " / " << r.err;
    }
    return {r.exit_code, out, r.err};
  }
  CliRun prove(const std::string& spec, const std::string& gains_text, const char* scalar = "double") {
    return run({"prove", write("spec.json", spec), "--scalar", scalar, "--gains", write("gains.json", gains_text)});
  }
  CliRun prove(const std::string& spec, const Json& gains, const char* scalar = "double") {
    return prove(spec, gains.dump(2), scalar);
  }
  CliRun recheck(const Json& certificate, const std::string& gains_path = {}) {
    std::vector<std::string> args{"prove", "--recheck", write("cert.json", certificate.dump(2))};
    if (!gains_path.empty()) args.insert(args.end(), {"--gains", gains_path});
    return run(args);
  }

  std::string dir_;
};

Json& record(Json& gains, const std::string& core) {
  for (Json& g : gains["gains"])
    if (g["core"] == core) return g;
  throw std::logic_error("no core " + core);
}

double value_of(const Json& hex) { return std::strtod(hex.get<std::string>().c_str(), nullptr); }

// The gains file with one scalar coefficient replaced (its decimal rendering dropped).
Json with_value(Json gains, const std::string& core, const std::string& field, double v) {
  Json& g = record(gains, core);
  g["fields"][field] = reference::to_hex(v);
  g.erase("decimal");
  return gains;
}

std::set<std::string> ids_with(const Json& cert, const std::string& status, const std::string& prefix = "") {
  std::set<std::string> out;
  for (const Json& o : cert["obligations"])
    if (o["status"] == status && o["id"].get<std::string>().rfind(prefix, 0) == 0) out.insert(o["id"]);
  return out;
}

Json witness_of(const Json& cert, const std::string& id) {
  for (const Json& o : cert["obligations"])
    if (o["id"] == id) return o["witness"];
  return nullptr;
}

std::set<std::string> all_deployed_ids(const std::string& law) {
  std::set<std::string> out;
  for (const std::string& name : proofs::deployed_coefficient_names(law)) out.insert("deployed." + name);
  return out;
}

TEST_F(ProveGains, TheToolsOwnEmittedGainsProveAndRecheck) {
  for (const char* scalar : {"double", "float"}) {
    for (const char* spec : {kPaper2BlockControlSpec, kPaper1DiscreteSpec, kPaper1ContinuousCertifiedSpec}) {
      const std::string law = parse_json_exact(spec)["law"];
      const Json gains = emitted(spec, scalar);
      const CliRun r = prove(spec, gains, scalar);
      ASSERT_EQ(r.exit_code, 0) << law << " " << scalar << " " << r.out.dump(1).substr(0, 3000);
      EXPECT_EQ(ids_with(r.out, "proved", "deployed."), all_deployed_ids(law)) << law;
      EXPECT_EQ(r.out["gains"]["scalar"], scalar);
      EXPECT_EQ(r.out["gains"]["sha256"].get<std::string>().size(), 64u);
      EXPECT_TRUE(r.out["gains"]["file_spec_sha256_matches"].get<bool>());
      const CliRun c = recheck(r.out, dir_ + "/gains.json");
      EXPECT_EQ(c.exit_code, 0) << c.out.dump();
      EXPECT_TRUE(c.out["gains_sha256_matches"].get<bool>());
    }
  }
}

TEST_F(ProveGains, EveryCoefficientOfTheDeploymentHasItsObligation) {
  for (const char* spec : {kPaper2BlockControlSpec, kPaper1DiscreteSpec, kPaper1ContinuousSpec}) {
    reference::ScopedDigits digits(kDefaultDigits);
    const Json j = parse_json_exact(spec);
    std::vector<std::string> names;
    for (const GainsRecord& r : deploy(j, "").records)
      for (const GainField& f : r.fields) names.push_back(std::string(core_name(r.core)) + "." + f.name);
    EXPECT_EQ(names, proofs::deployed_coefficient_names(j["law"])) << j["law"];
  }
}

// The closed forms of the consistency obligations against the reference's deployment at 60
// digits (two transcriptions of [P2 (1)], [P2 (3)], [P2 (5)-(8)]): each reference value lies within 1e-45
// (relative) of its exact enclosure.
TEST(ProveGainsExact, BlockControlEnclosuresContainTheReferenceValues) {
  reference::ScopedDigits digits(60);
  const Json spec = parse_json_exact(kPaper2BlockControlSpec);
  const auto records = deploy(spec, "").records;
  const proofs::BlockControlSpecValues s{Rational(14),       Rational(2, 5),  Rational(377, 1000), Rational(101, 10),
                                         Rational(516, 1250), Rational(2),    Rational(1, 100),    Rational(1, 1000),
                                         Rational(9, 10),    Rational(9, 10), Rational(330),       Rational(19, 10),
                                         Rational(1, 2),     Rational(-1, 2)};
  for (const proofs::DeployedCoefficient& c : proofs::block_control_exact_coefficients(s)) {
    Rational reference_value = 0;
    for (const GainsRecord& r : records)
      if (core_name(r.core) == c.core) reference_value = r.field(c.field).exact.at(0);
    const Rational slack = abs(reference_value) / Rational(boost::multiprecision::pow(proofs::BigInt(10), 45));
    EXPECT_LE(c.exact[0].lower - slack, reference_value) << c.core << "." << c.field;
    EXPECT_GE(c.exact[0].upper + slack, reference_value) << c.core << "." << c.field;
    EXPECT_LT(c.exact[0].upper - c.exact[0].lower, abs(reference_value) * proofs::ulp_of(1, "double") / 1000 + slack)
        << c.field << ": the enclosure is far narrower than one ulp";
  }
}

TEST(ProveGainsExact, UlpAndTheOneUlpClaim) {
  EXPECT_EQ(proofs::ulp_of(1, "double"), Rational(1) / Rational(proofs::BigInt(1) << 52));
  EXPECT_EQ(proofs::ulp_of(Rational(3, 4), "float"), Rational(1) / Rational(proofs::BigInt(1) << 24));
  EXPECT_EQ(proofs::ulp_of(-2, "float"), Rational(1) / Rational(proofs::BigInt(1) << 22));
  EXPECT_EQ(proofs::ulp_of(0, "float"), Rational(1) / Rational(proofs::BigInt(1) << 149));
  const Rational x(1, 3), u = proofs::ulp_of(x, "double");
  auto verdict = [&](const Rational& given, proofs::Interval exact) {
    return proofs::prove_deployed_coefficient({"block_control", "c1", {given}, {exact}}, "double").status;
  };
  EXPECT_EQ(verdict(x + u, proofs::Interval::point(x)), proofs::Status::kProved);          // exactly one ulp away
  EXPECT_EQ(verdict(x + u + u / 8, proofs::Interval::point(x)), proofs::Status::kRefuted); // beyond it
  EXPECT_EQ(verdict(x + u, {x - u / 4, x}), proofs::Status::kUnknown);  // the enclosure straddles the bound
  EXPECT_THROW(proofs::ulp_of(1, "half"), InputError);
}

TEST_F(ProveGains, AFieldMovedByTwoUlpIsRefutedNamingIt) {
  Json gains = emitted(kPaper2BlockControlSpec);
  for (const auto& [core, field] : std::vector<std::pair<std::string, std::string>>{
           {"block_control", "k2"}, {"block_control", "c_theta"}, {"flux_load_observer", "l2"}, {"motor_discrete", "T_over_sigma"}}) {
    const double v = value_of(record(gains, core)["fields"][field]);
    const double away = v > 0 ? INFINITY : -INFINITY;  // away from 0: the same binade's ulp
    const double moved = std::nextafter(std::nextafter(v, away), away);
    const CliRun r = prove(kPaper2BlockControlSpec, with_value(gains, core, field, moved));
    EXPECT_EQ(r.exit_code, 1) << field;
    EXPECT_EQ(ids_with(r.out, "refuted", "deployed."), std::set<std::string>{"deployed." + core + "." + field});
    EXPECT_EQ(witness_of(r.out, "deployed." + core + "." + field)["violated"], Json::array({core + "." + field}));
  }
  Json single = emitted(kPaper2BlockControlSpec, "float");  // a float coefficient: 2 float ulp
  Json& a = record(single, "flux_load_observer")["fields"]["a"];
  a = reference::to_hex(std::nextafter(std::nextafter(std::strtof(a.get<std::string>().c_str(), nullptr), 2.0f), 2.0f));
  record(single, "flux_load_observer").erase("decimal");
  const CliRun f = prove(kPaper2BlockControlSpec, single, "float");
  EXPECT_EQ(f.exit_code, 1);
  EXPECT_EQ(ids_with(f.out, "refuted", "deployed."), std::set<std::string>{"deployed.flux_load_observer.a"});

  Json sector = emitted(kPaper1DiscreteSpec);  // a vector entry: S_d[1]
  Json& S = record(sector, "pr_sector_discrete")["fields"]["S_d"]["values"][1];
  const double away = value_of(S) > 0 ? INFINITY : -INFINITY;
  S = reference::to_hex(std::nextafter(std::nextafter(value_of(S), away), away));
  record(sector, "pr_sector_discrete").erase("decimal");
  const CliRun r = prove(kPaper1DiscreteSpec, sector);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(ids_with(r.out, "refuted", "deployed."), std::set<std::string>{"deployed.pr_sector_discrete.S_d"});
  EXPECT_EQ(witness_of(r.out, "deployed.pr_sector_discrete.S_d")["violated"], Json::array({"pr_sector_discrete.S_d[1]"}));
}

TEST_F(ProveGains, ThePrintedMTorqueFactorIsRefutedOnC1) {
  // [P2 errata 1]: the printed c1 = (mu/alpha)(1 - a) M, the derived one has no M (M = 0.377 H).
  const Json gains = emitted(kPaper2BlockControlSpec);
  Json printed = gains;
  for (const char* core : {"block_control", "flux_load_observer"}) {
    const double c1 = value_of(record(printed, core)["fields"]["c1"]);
    printed = with_value(printed, core, "c1", c1 * 0.377);
  }
  const CliRun r = prove(kPaper2BlockControlSpec, printed);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(ids_with(r.out, "refuted"),
            (std::set<std::string>{"deployed.block_control.c1", "deployed.flux_load_observer.c1"}));
}

TEST_F(ProveGains, AStaleSamplingPeriodIsRefutedOnEveryCoefficientThatDependsOnIt) {
  Json stale_spec = parse_json_exact(kPaper2BlockControlSpec);
  stale_spec["T"] = "0.002";  // the firmware was generated for T = 2 ms, the spec says 1 ms
  const CliRun r = prove(kPaper2BlockControlSpec, emitted(stale_spec.dump()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(r.out["gains"]["file_spec_sha256_matches"].get<bool>());
  const std::set<std::string> independent_of_T{"k1", "k2", "u0", "u0_sq", "g", "np", "psi2_min", "l1", "l2"};
  for (const std::string& name : proofs::deployed_coefficient_names("block_control")) {
    const std::string field = name.substr(name.find('.') + 1);
    const std::string expected = independent_of_T.count(field) ? "proved" : "refuted";
    EXPECT_EQ(ids_with(r.out, expected).count("deployed." + name), 1u) << name << " should be " << expected;
  }
  EXPECT_EQ(ids_with(r.out, "refuted").count("deployed.block_control.T_s"), 1u);
}

TEST_F(ProveGains, ARefutedStoredSBIsAFaithfulRecordThatRechecks) {
  Json gains = emitted(kPaper1ContinuousCertifiedSpec);
  const double SB = value_of(record(gains, "pr_sector_continuous")["fields"]["SB"]);
  const CliRun r = prove(kPaper1ContinuousCertifiedSpec, with_value(gains, "pr_sector_continuous", "SB", 2 * SB));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(ids_with(r.out, "refuted"), std::set<std::string>{"deployed.pr_sector_continuous.SB"});
  const CliRun c = recheck(r.out);  // the refutation is re-decided, not an input to reject
  EXPECT_EQ(c.exit_code, 0) << c.out.dump();
  EXPECT_FALSE(c.out["all_proved"].get<bool>());
}

TEST_F(ProveGains, MalformedGainsFilesExit2NamingTheField) {
  const Json gains = emitted(kPaper2BlockControlSpec);
  auto expect_field = [&](const Json& g, const std::string& field, const std::string& code, const char* scalar = "double") {
    const CliRun r = prove(kPaper2BlockControlSpec, g, scalar);
    EXPECT_EQ(r.exit_code, 2) << field << " " << r.out.dump();
    EXPECT_EQ(r.out["error"]["field"], field) << r.out.dump();
    EXPECT_EQ(r.out["error"]["code"], code) << field;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  };
  Json g = gains;
  record(g, "block_control")["fields"].erase("c1");
  expect_field(g, "gains.block_control.c1", "missing_field");
  g = gains;
  record(g, "block_control")["fields"]["c9"] = "0x1p+0";
  expect_field(g, "gains.block_control.c9", "unknown_field");
  g = gains;
  record(g, "block_control")["fields"]["c1"] = true;
  expect_field(g, "gains.block_control.c1", "wrong_type");
  for (const char* text : {"inf", "nan", "-Infinity", "junk", ""}) {
    g = gains;
    record(g, "flux_load_observer")["fields"]["l2"] = text;
    expect_field(g, "gains.flux_load_observer.l2", "not_a_number");
  }
  g = gains;
  record(g, "flux_load_observer")["fields"]["l2"] = "-0x1p+1024";  // finite, beyond every double
  expect_field(g, "gains.flux_load_observer.l2", "not_representable");
  g = gains;
  record(g, "block_control")["fields"]["k1"] = "0.9";  // a decimal no double holds exactly
  expect_field(g, "gains.block_control.k1", "not_representable");
  g = gains;
  record(g, "block_control")["fields"]["c1"] = reference::to_hex(value_of(record(g, "block_control")["fields"]["c1"]) * 2);
  expect_field(g, "gains.block_control.decimal.c1", "inconsistent");  // hex edited, decimal stale
  g = gains;
  g["gains"][0]["core"] = "pr_sector_discrete";
  expect_field(g, "gains.gains[0].core", "wrong_value");
  expect_field(emitted(kPaper1DiscreteSpec), "gains.gains[0].core", "wrong_value");  // another law's file
  g = gains;
  g["gains"].erase(2);
  expect_field(g, "gains.motor_discrete", "missing_field");
  g = gains;
  g["comment"] = "x";
  expect_field(g, "gains.comment", "unknown_field");
  g = gains;
  record(g, "block_control")["mode"] = "kObserver";
  expect_field(g, "gains.block_control.mode", "wrong_value");
  expect_field(emitted(kPaper2BlockControlSpec, "float"), "gains.scalar", "wrong_value");
  const CliRun utf8 = prove(kPaper2BlockControlSpec, std::string("{\"gains\": \"\xff\"}"));
  EXPECT_EQ(utf8.exit_code, 2);
  EXPECT_EQ(utf8.out["error"]["field"], "gains");
  EXPECT_EQ(utf8.out["error"]["code"], "invalid_utf8");
}

TEST_F(ProveGains, TamperedCertificatesAreRejected) {
  const Json gains = emitted(kPaper2BlockControlSpec);
  const CliRun proved = prove(kPaper2BlockControlSpec, gains);
  ASSERT_EQ(proved.exit_code, 0);
  const Json cert = proved.out;
  auto obligation = [](Json& c, const std::string& id) -> Json& {
    for (Json& o : c["obligations"])
      if (o["id"] == id) return o;
    throw std::logic_error("no obligation " + id);
  };
  {  // a deployed.* obligation deleted
    Json c = cert;
    for (std::size_t i = 0; i < c["obligations"].size(); ++i)
      if (c["obligations"][i]["id"] == "deployed.block_control.c1") c["obligations"].erase(i);
    const CliRun r = recheck(c);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.out["missing"], Json::array({"deployed.block_control.c1"}));
  }
  {  // renamed
    Json c = cert;
    obligation(c, "deployed.block_control.c1")["id"] = "deployed.block_control.c1_checked";
    const CliRun r = recheck(c);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.out["unexpected"], Json::array({"deployed.block_control.c1_checked"}));
  }
  {  // a given value changed under its verdict
    Json c = cert;
    c["gains"]["coefficients"][3]["given"][0] = reference::to_hex(0.5);
    const CliRun r = recheck(c);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.out["failed"], Json::array({"deployed.block_control.c1"})) << r.out.dump();
  }
  {  // the spec the exact values come from changed (the printed-M variant would pass its c1)
    Json c = cert;
    c["gains"]["spec"]["M"] = "1";
    EXPECT_EQ(recheck(c).exit_code, 1);
    c["gains"]["spec"]["Lr"] = "0";  // nothing is divided by it: a malformed certificate
    const CliRun r = recheck(c);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.out["error"]["field"], "gains.spec.Lr");
  }
  {  // the stability obligations decided on other values than the given ones
    Json c = cert;
    c["inputs"]["k1"] = "1/2";
    obligation(c, "block_control.k1_range")["witness"]["k1"] = "1/2";
    const CliRun r = recheck(c);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.out["inputs_rejected"][0]["field"], "inputs.k1") << r.out.dump();
  }
  {  // a refuted consistency verdict flipped to proved
    const Json moved = with_value(gains, "block_control", "k2", std::nextafter(std::nextafter(0.9, 1.0), 1.0));
    Json c = prove(kPaper2BlockControlSpec, moved).out;
    obligation(c, "deployed.block_control.k2")["status"] = "proved";
    c["all_proved"] = true;
    const CliRun r = recheck(c);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.out["failed"], Json::array({"deployed.block_control.k2"}));
  }
  {  // the certificate is not of the gains file given to --recheck
    const CliRun r = recheck(cert, write("other.json", with_value(gains, "block_control", "k1", 0.5).dump()));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_FALSE(r.out["gains_sha256_matches"].get<bool>());
  }
}

// In-process: the library call the CLI makes, on the tool's own rounding.
TEST(ProveGainsLibrary, TheOwnDeploymentProvesInProcess) {
  reference::ScopedDigits digits(kDefaultDigits);
  const Json spec = parse_json_exact(kPaper2BlockControlSpec);
  const Json gains = gains_json(deploy(spec, "").records, "double", "0");
  const Json cert = prove_gains_certificate(spec, "spec-hash", gains, "gains-hash", "double");
  EXPECT_TRUE(cert["all_proved"].get<bool>());
  EXPECT_EQ(cert["obligations"].size(), proofs::obligation_ids("block_control").size() +
                                            proofs::deployed_coefficient_names("block_control").size());
  EXPECT_TRUE(proofs::recheck_certificate(cert).ok());
  EXPECT_FALSE(cert["gains"]["file_spec_sha256_matches"].get<bool>());  // "0" is not "spec-hash"
}

}  // namespace
}  // namespace imsmc::oracle
