// The "enclose" option of the step ops (docs/cli.md "Enclosures of the deployed laws"): with
// "enclose": true the request goes to the rigorous room instead of the reference.
#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/oracle/rigorous/enclosure.hpp"
#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle {

EvalHandler with_enclosure(const std::string& op, EvalHandler plain) {
  return [op, plain](const Json& request) -> Json {
    const Json* enclose = optional(request, "enclose");
    if (enclose == nullptr) return plain(request);
    if (!enclose->is_boolean()) throw InputError("wrong_type", "enclose", "expected true or false");
    if (enclose->get<bool>()) return rigorous::enclose_request(op, request);
    Json reference_request = request;  // "enclose": false is the reference op
    reference_request.erase("enclose");
    return plain(reference_request);
  };
}

}  // namespace imsmc::oracle
