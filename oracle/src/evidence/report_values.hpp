// Private to the evidence room: the report's tables and prose values computed from the run
// (the campaign's summary, the certificates, the scenarios' traces in the bundle) and the
// verdict that opens the report.
#ifndef IMSMC_ORACLE_SRC_EVIDENCE_REPORT_VALUES_HPP
#define IMSMC_ORACLE_SRC_EVIDENCE_REPORT_VALUES_HPP

#include <cstddef>
#include <string>
#include <vector>

#include "evidence_report.hpp"
#include "imsmc/oracle/diff/diff.hpp"

namespace imsmc::oracle::evidence {

/// The obligations of the certificates, counted as the verdict needs them.
struct CertificateTally {
  std::size_t certificates = 0, obligations = 0, proved = 0, refuted = 0, unknown = 0;
  bool all_rechecked = true;
  std::vector<std::string> expected_refuted, unexpected_refuted, expected_not_refuted;  ///< "config.scalar: id"
};

/// One certificate's row of the certificates table, its obligations' rows (with epsilon and rho)
/// and its counts.
void add_certificate(const std::string& configuration, const std::string& scalar, const Json& certificate,
                     bool rechecked, ReportContent& report, CertificateTally& tally);

/// The campaign table (with each core's tolerance rules and boundary decisions, as its worst
/// sample states them) and the boundary table, and the values boundary.CORE.SCALAR, samples.*,
/// share.*, aimed.* and aimed_ratio.* of every core.
void add_campaign(const CampaignSummary& campaign, ReportContent& report);

/// The values the findings read from the scenarios' traces in the bundle (p1d_active_k, ...).
void add_scenario_values(ReportContent& report);

/// What the verdict summarises besides the certificates and the campaign.
struct RunCounts {
  std::size_t designs = 0, scenarios = 0, figures = 0, scenario_warnings = 0, failed_target_runs = 0;
  Json scenario_seeds = Json::object();  ///< scenario -> the seed of its load noise (manifest.json)
};

/// The verdict table and the values verdict / verdict_reason / expected_refutations; reads
/// traceability.json, coverage.json and pil-report.json of the bundle. Returns whether it passes.
bool add_verdict(const CertificateTally& tally, const CampaignSummary& campaign, const RunCounts& counts,
                 ReportContent& report);

}  // namespace imsmc::oracle::evidence

#endif  // IMSMC_ORACLE_SRC_EVIDENCE_REPORT_VALUES_HPP
