// `imsmc eval`: JSON Lines in, one JSON line out per request, in order.
#include <iostream>
#include <string>

#include "imsmc/oracle/commands.hpp"
#include "imsmc/oracle/contract.hpp"
#include "imsmc/oracle/eval.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::oracle {

const EvalRegistry& eval_registry() {
  static const EvalRegistry registry = [] {
    EvalRegistry r;
    register_design_ops(r);
    register_motor_ops(r);
    register_law_ops(r);
    return r;
  }();
  return registry;
}

Json evaluate_line(const std::string& line) {
  Json id = nullptr;
  try {
    const Json request = parse_json_exact(line);
    if (!request.is_object()) {
      throw InputError("wrong_type", "(request)", "each line must be a JSON object");
    }
    if (const auto it = request.find("id"); it != request.end()) id = *it;
    const Json& op = require(request, "op");
    if (!op.is_string()) throw InputError("wrong_type", "op", "expected a string");
    const auto& registry = eval_registry();
    const auto handler = registry.find(op.get<std::string>());
    if (handler == registry.end()) {
      std::string names;
      for (const auto& [name, fn] : registry) names += (names.empty() ? "" : ", ") + name;
      throw InputError("unknown_op", "op", "unknown op \"" + op.get<std::string>() + "\" (known: " + names + ")");
    }
    Json result = handler->second(request);
    Json out = Json::object();
    out["id"] = id;
    out["ok"] = true;
    for (auto it = result.begin(); it != result.end(); ++it) out[it.key()] = it.value();
    return out;
  } catch (const InputError& e) {
    Json out = error_object(e.code(), e.field(), e.message());
    out["id"] = id;
    out["ok"] = false;
    return out;
  } catch (const std::exception& e) {
    Json out = error_object("internal", "", e.what());
    out["id"] = id;
    out["ok"] = false;
    return out;
  }
}

int run_eval(const EvalOptions& options) {
  reference::ScopedDigits digits(options.digits);
  std::string line;
  while (std::getline(std::cin, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank lines
    std::cout << evaluate_line(line).dump() << '\n' << std::flush;
  }
  return kExitOk;
}

}  // namespace imsmc::oracle
