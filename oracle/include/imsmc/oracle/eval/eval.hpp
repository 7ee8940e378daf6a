// The `imsmc eval` service: ops registered by name, evaluated with the reference at MpDyn
// (the `--digits` precision). Each op module registers its ops in its own source file.
#ifndef IMSMC_ORACLE_EVAL_HPP
#define IMSMC_ORACLE_EVAL_HPP

#include <functional>
#include <map>
#include <string>

#include "imsmc/oracle/deploy/deployment.hpp"
#include "imsmc/oracle/io/json_io.hpp"

namespace imsmc::oracle {

/// Takes the whole request object; returns the result fields (without "id"/"ok").
/// Throws InputError for bad requests (field paths relative to the request, e.g. "spec.Q").
using EvalHandler = std::function<Json(const Json& request)>;
using EvalRegistry = std::map<std::string, EvalHandler>;

void register_design_ops(EvalRegistry& registry);  ///< zoh, care, dare, design (ops_design.cc)
void register_motor_ops(EvalRegistry& registry);   ///< motor.* (ops_motor.cc)
void register_law_ops(EvalRegistry& registry);     ///< *.step (ops_laws.cc)
void register_sector_general_ops(EvalRegistry& registry);  ///< sector.general (ops_sector_general.cc)
void register_foc_ops(EvalRegistry& registry);     ///< foc.flux_reference (ops_foc.cc)

/// `plain` with the "enclose" option (ops_enclose.cc): a request with "enclose": true and
/// "gains": "float"|"double" is answered by the rigorous enclosure of the deployed law.
EvalHandler with_enclosure(const std::string& op, EvalHandler plain);

/// All ops.
const EvalRegistry& eval_registry();

/// Evaluates one request line; never throws (errors become {"ok": false, "error": ...}).
Json evaluate_line(const std::string& line);

/// The design record of a spec (docs/cli.md, `imsmc design`), at MpDyn; `path` names the
/// spec in error fields ("" for a spec file, "spec" inside an eval request). The spec is parsed
/// and designed once (design_law): the eval op "design", which is handed a spec.
Json design_record(const Json& spec, const std::string& path);

/// The design record of a design already made (a Deployment's `design`): the same JSON as
/// design_record(spec, path) of the spec it was designed from, at the precision it was designed.
Json design_record(const LawDesign& design);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_EVAL_HPP
