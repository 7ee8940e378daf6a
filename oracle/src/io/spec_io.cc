// JSON -> validated reference specs (docs/cli.md, the spec forms of `imsmc design`).
#include "imsmc/oracle/io/spec_io.hpp"

#include <algorithm>
#include <cstring>

#include "imsmc/oracle/io/text.hpp"
#include "imsmc/reference/errors.hpp"
#include "imsmc/reference/numeric_io.hpp"

namespace imsmc::oracle {

void reject_unknown_fields(const Json& j, std::initializer_list<const char*> allowed,
                           const std::string& path) {
  require_object(j, path);
  for (auto it = j.begin(); it != j.end(); ++it) {
    const bool known = std::any_of(allowed.begin(), allowed.end(),
                                   [&](const char* a) { return it.key() == a; });
    if (!known) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      throw InputError("unknown_field", join_path(path, sanitize_text(it.key(), 200)),
                       "unknown field (expected one of: " + list + ")");
    }
  }
}

Law read_law(const Json& spec, const std::string& path) {
  const Json& law = require(spec, "law", path);
  const std::string field = join_path(path, "law");
  if (!law.is_string()) throw InputError("wrong_type", field, std::string("expected a string, got ") + law.type_name());
  const auto& name = law.get_ref<const std::string&>();
  if (name == "pr_sector_continuous") return Law::kPrSectorContinuous;
  if (name == "pr_sector_discrete") return Law::kPrSectorDiscrete;
  if (name == "block_control") return Law::kBlockControl;
  throw InputError("unknown_law", field,
                   "unknown law \"" + sanitize_text(name, 100) +
                       "\" (expected pr_sector_continuous, pr_sector_discrete or block_control)");
}

const char* law_name(Law law) {
  switch (law) {
    case Law::kPrSectorContinuous: return "pr_sector_continuous";
    case Law::kPrSectorDiscrete: return "pr_sector_discrete";
    case Law::kBlockControl: return "block_control";
  }
  return "?";
}

namespace {
std::string prefix_of(const std::string& path) { return path.empty() ? std::string() : path + "."; }

// Sampling periods beyond these bounds mean a unit error, and they make the design and the
// models' integration unbounded in time (docs/cli.md, "Limits").
template <typename T>
void check_period(const T& period, const T& max_seconds, const std::string& field) {
  if (period > max_seconds) {
    throw InputError("out_of_range", field,
                     "sampling period above " + reference::to_decimal(max_seconds, 3) + " s (is the unit seconds?)");
  }
}

// The plant dimension, checked on the raw JSON before any number is read.
void check_state_dimension(const Json& j, const std::string& path) {
  const Json& A = require(j, "A", path);
  if (A.is_array() && A.size() > kMaxStateDimension) {
    throw InputError("bad_dimension", join_path(path, "A"),
                     "state dimension " + std::to_string(A.size()) + " exceeds the supported maximum of " +
                         std::to_string(kMaxStateDimension));
  }
}
}  // namespace

template <typename T>
reference::ContinuousSectorSpec<T> read_continuous_sector_spec(const Json& j, const std::string& path) {
  reject_unknown_fields(j, {"law", "A", "B", "Q", "r", "alpha", "K"}, path);
  check_state_dimension(j, path);
  reference::ContinuousSectorSpec<T> s;
  s.A = read_matrix<T>(require(j, "A", path), join_path(path, "A"));
  s.B = read_matrix<T>(require(j, "B", path), join_path(path, "B"));
  s.Q = read_matrix<T>(require(j, "Q", path), join_path(path, "Q"));
  s.r = read_scalar<T>(require(j, "r", path), join_path(path, "r"));
  s.alpha = read_scalar<T>(require(j, "alpha", path), join_path(path, "alpha"));
  s.K = read_scalar<T>(require(j, "K", path), join_path(path, "K"));
  reference::validate(s, prefix_of(path));
  return s;
}

template <typename T>
reference::DiscreteSectorSpec<T> read_discrete_sector_spec(const Json& j, const std::string& path) {
  reject_unknown_fields(j, {"law", "A", "B", "Q", "Ts", "r", "Kd", "alpha"}, path);
  check_state_dimension(j, path);
  reference::DiscreteSectorSpec<T> s;
  s.A = read_matrix<T>(require(j, "A", path), join_path(path, "A"));
  s.B = read_matrix<T>(require(j, "B", path), join_path(path, "B"));
  s.Q = read_matrix<T>(require(j, "Q", path), join_path(path, "Q"));
  s.Ts = read_scalar<T>(require(j, "Ts", path), join_path(path, "Ts"));
  s.r = read_scalar<T>(require(j, "r", path), join_path(path, "r"));
  s.Kd = read_scalar<T>(require(j, "Kd", path), join_path(path, "Kd"));
  if (const Json* a = optional(j, "alpha", path); a != nullptr && !a->is_null()) {
    s.alpha = read_scalar<T>(*a, join_path(path, "alpha"));
  }
  reference::validate(s, prefix_of(path));
  check_period(s.Ts, T(kMaxSectorPeriodSeconds), join_path(path, "Ts"));
  return s;
}

template <typename T>
reference::MotorParams<T> read_motor(const Json& j, const std::string& path) {
  reject_unknown_fields(j, {"Rs", "Ls", "M", "Rr", "Lr", "np", "J", "f"}, path);
  reference::MotorParams<T> m;
  m.Rs = read_scalar<T>(require(j, "Rs", path), join_path(path, "Rs"));
  m.Ls = read_scalar<T>(require(j, "Ls", path), join_path(path, "Ls"));
  m.M = read_scalar<T>(require(j, "M", path), join_path(path, "M"));
  m.Rr = read_scalar<T>(require(j, "Rr", path), join_path(path, "Rr"));
  m.Lr = read_scalar<T>(require(j, "Lr", path), join_path(path, "Lr"));
  m.np = read_scalar<T>(require(j, "np", path), join_path(path, "np"));
  m.J = read_scalar<T>(require(j, "J", path), join_path(path, "J"));
  if (const Json* f = optional(j, "f", path)) m.f = read_scalar<T>(*f, join_path(path, "f"));
  reference::validate(m, prefix_of(path));
  return m;
}

template <typename T>
reference::BlockControlSpec<T> read_block_control_spec(const Json& j, const std::string& path) {
  reject_unknown_fields(j, {"law", "motor", "T", "k1", "k2", "u0", "g", "l1", "l2", "mode"}, path);
  reference::BlockControlSpec<T> s;
  s.motor = read_motor<T>(require(j, "motor", path), join_path(path, "motor"));
  s.T_s = read_scalar<T>(require(j, "T", path), join_path(path, "T"));
  s.k1 = read_scalar<T>(require(j, "k1", path), join_path(path, "k1"));
  s.k2 = read_scalar<T>(require(j, "k2", path), join_path(path, "k2"));
  s.u0 = read_scalar<T>(require(j, "u0", path), join_path(path, "u0"));
  s.g = read_scalar<T>(require(j, "g", path), join_path(path, "g"));
  s.l1 = read_scalar<T>(require(j, "l1", path), join_path(path, "l1"));
  s.l2 = read_scalar<T>(require(j, "l2", path), join_path(path, "l2"));
  if (const Json* mode = optional(j, "mode", path)) {
    const std::string field = join_path(path, "mode");
    if (!mode->is_string()) throw InputError("wrong_type", field, "expected \"full_state\" or \"observer\"");
    const auto& m = mode->get_ref<const std::string&>();
    if (m == "full_state") {
      s.mode = reference::BlockControlMode::kFullState;
    } else if (m == "observer") {
      s.mode = reference::BlockControlMode::kObserver;
    } else {
      throw InputError("out_of_range", field, "expected \"full_state\" or \"observer\", got \"" + sanitize_text(m, 100) + "\"");
    }
  }
  reference::validate(s, prefix_of(path));
  check_period(s.T_s, T(kMaxMotorPeriodSeconds), join_path(path, "T"));
  return s;
}

template <typename T>
AnySpec<T> read_spec(const Json& j, const std::string& path) {
  switch (read_law(j, path)) {
    case Law::kPrSectorContinuous: return read_continuous_sector_spec<T>(j, path);
    case Law::kPrSectorDiscrete: return read_discrete_sector_spec<T>(j, path);
    case Law::kBlockControl: return read_block_control_spec<T>(j, path);
  }
  throw std::logic_error("unreachable");
}

template <typename T>
void check_motor_period(const T& period, const std::string& field) {
  check_period(period, T(kMaxMotorPeriodSeconds), field);
}

#define IMSMC_SPEC_IO_INSTANTIATE(T)                                                               \
  template reference::ContinuousSectorSpec<T> read_continuous_sector_spec<T>(const Json&,          \
                                                                             const std::string&); \
  template reference::DiscreteSectorSpec<T> read_discrete_sector_spec<T>(const Json&,              \
                                                                         const std::string&);     \
  template reference::MotorParams<T> read_motor<T>(const Json&, const std::string&);              \
  template reference::BlockControlSpec<T> read_block_control_spec<T>(const Json&,                  \
                                                                     const std::string&);         \
  template AnySpec<T> read_spec<T>(const Json&, const std::string&);                               \
  template void check_motor_period<T>(const T&, const std::string&);
IMSMC_FOR_EACH_REFERENCE_SCALAR(IMSMC_SPEC_IO_INSTANTIATE)

}  // namespace imsmc::oracle
