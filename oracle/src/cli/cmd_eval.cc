// `imsmc eval`: JSON Lines in, one JSON line out per request, in order.
#include <iostream>
#include <string>

#include "imsmc/oracle/cli/commands.hpp"
#include "imsmc/oracle/eval/eval.hpp"
#include "imsmc/oracle/io/contract.hpp"
#include "imsmc/oracle/io/text.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/scalar.hpp"

namespace imsmc::oracle {

const EvalRegistry& eval_registry() {
  static const EvalRegistry registry = [] {
    EvalRegistry r;
    register_design_ops(r);
    register_motor_ops(r);
    register_law_ops(r);
    register_sector_general_ops(r);
    register_foc_ops(r);
    return r;
  }();
  return registry;
}

namespace {

// The first output rendered as NaN or an infinity ("nan", "inf", "-inf": reference/numeric_io.hpp),
// as a field path ("Phi[0][1]", "x.omega"), or "" when every output is finite.
std::string first_non_finite(const Json& j, const std::string& path) {
  if (j.is_string()) {
    const auto& s = j.get_ref<const std::string&>();
    return s == "nan" || s == "inf" || s == "-inf" ? path : std::string();
  }
  if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      std::string found = first_non_finite(j[i], path + "[" + std::to_string(i) + "]");
      if (!found.empty()) return found;
    }
  }
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      std::string found = first_non_finite(it.value(), join_path(path, it.key()));
      if (!found.empty()) return found;
    }
  }
  return {};
}

// The request's id, recovered from a line with ill-formed UTF-8 by reading it with every bad
// byte replaced: the answer can then carry its id, and the stream goes on.
Json id_of_unreadable_line(const std::string& line) {
  std::string repaired;
  for (std::size_t i = 0; i < line.size();) {
    const std::string_view rest(line.data() + i, line.size() - i);
    const auto bad = first_invalid_utf8(rest);
    const std::size_t good = bad ? *bad : rest.size();
    repaired.append(rest.substr(0, good));
    i += good;
    if (bad) {
      repaired += "\xEF\xBF\xBD";  // U+FFFD
      ++i;
    }
  }
  try {
    const Json request = Json::parse(repaired);
    if (request.is_object() && request.contains("id")) return request["id"];
  } catch (const std::exception&) {
  }
  return nullptr;
}

Json error_answer(const Json& id, const std::string& code, const std::string& field, const std::string& message) {
  Json out = error_object(code, field, message);
  out["id"] = id;
  out["ok"] = false;
  return out;
}

}  // namespace

Json evaluate_line(const std::string& line) {
  Json id = nullptr;
  try {
    if (line.size() > kMaxJsonTextBytes) throw InputError("too_large", "(request)", "request line exceeds 64 MiB");
    const Json request = parse_json_exact(line);
    if (!request.is_object()) {
      throw InputError("wrong_type", "(request)", "each line must be a JSON object");
    }
    if (const auto it = request.find("id"); it != request.end()) id = *it;
    const std::string& op = require_string(request, "op");
    const auto& registry = eval_registry();
    const auto handler = registry.find(op);
    if (handler == registry.end()) {
      std::string names;
      for (const auto& [name, fn] : registry) names += (names.empty() ? "" : ", ") + name;
      throw InputError("unknown_op", "op", "unknown op \"" + sanitize_text(op, 100) + "\" (known: " + names + ")");
    }
    Json result = handler->second(request);
    if (const std::string bad = first_non_finite(result, ""); !bad.empty()) {
      throw InputError("not_finite", bad,
                       "op " + op + ": output " + bad + " is not finite (the inputs overflow the model or the law)");
    }
    Json out = Json::object();
    out["id"] = id;
    out["ok"] = true;
    for (auto it = result.begin(); it != result.end(); ++it) out[it.key()] = it.value();
    return out;
  } catch (const InputError& e) {
    // parse_json_exact validates UTF-8 first; only then is the id read around the bad bytes.
    if (e.code() == "invalid_utf8") id = id_of_unreadable_line(line);
    return error_answer(id, e.code(), e.field(), e.message());
  } catch (const std::exception& e) {
    return error_answer(id, "internal", "", std::string("internal error: ") + e.what());
  }
}

int run_eval(const EvalOptions& options) {
  reference::ScopedDigits digits(options.digits);
  std::string line;
  while (std::getline(std::cin, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank lines
    // The answer only quotes text that passed UTF-8 validation or was sanitised; the replacing
    // handler is the last guard, so one line can never end the service.
    std::cout << evaluate_line(line).dump(-1, ' ', false, Json::error_handler_t::replace) << '\n' << std::flush;
  }
  return kExitOk;
}

}  // namespace imsmc::oracle
