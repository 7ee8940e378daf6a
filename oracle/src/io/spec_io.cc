// JSON -> validated reference specs (docs/cli.md, the spec forms of `imsmc design`).
#include "imsmc/oracle/io/spec_io.hpp"

#include <algorithm>
#include <cstring>
#include <initializer_list>
#include <utility>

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

namespace {
// Each law and its name in a spec's "law" field.
constexpr std::pair<Law, const char*> kLawNames[] = {{Law::kPrSectorContinuous, "pr_sector_continuous"},
                                                     {Law::kPrSectorDiscrete, "pr_sector_discrete"},
                                                     {Law::kBlockControl, "block_control"}};
}  // namespace

Law read_law(const Json& spec, const std::string& path) {
  const Json& law = require(spec, "law", path);
  const std::string field = join_path(path, "law");
  if (!law.is_string()) throw InputError("wrong_type", field, std::string("expected a string, got ") + law.type_name());
  const auto& name = law.get_ref<const std::string&>();
  for (const auto& [value, law_text] : kLawNames) {
    if (name == law_text) return value;
  }
  throw InputError("unknown_law", field,
                   "unknown law \"" + sanitize_text(name, 100) +
                       "\" (expected pr_sector_continuous, pr_sector_discrete or block_control)");
}

const char* law_name(Law law) {
  for (const auto& [value, law_text] : kLawNames) {
    if (law == value) return law_text;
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

// The required fields of a spec, read in the order listed (the first bad one is the one
// reported): a JSON key and the member of the struct it is read into.
template <typename Value, typename S>
using Field = std::pair<const char*, Value S::*>;

template <typename T, typename S>
void read_matrices(const Json& j, const std::string& path, S& s,
                   std::initializer_list<Field<reference::Mat<T>, S>> fields) {
  for (const auto& [name, member] : fields) s.*member = read_matrix<T>(require(j, name, path), join_path(path, name));
}

template <typename T, typename S>
void read_scalars(const Json& j, const std::string& path, S& s, std::initializer_list<Field<T, S>> fields) {
  for (const auto& [name, member] : fields) s.*member = read_scalar<T>(require(j, name, path), join_path(path, name));
}
}  // namespace

template <typename T>
reference::ContinuousSectorSpec<T> read_continuous_sector_spec(const Json& j, const std::string& path) {
  reject_unknown_fields(j, {"law", "A", "B", "Q", "r", "alpha", "K"}, path);
  check_state_dimension(j, path);
  using S = reference::ContinuousSectorSpec<T>;
  S s;
  read_matrices<T>(j, path, s, {{"A", &S::A}, {"B", &S::B}, {"Q", &S::Q}});
  read_scalars<T>(j, path, s, {{"r", &S::r}, {"alpha", &S::alpha}, {"K", &S::K}});
  reference::validate(s, prefix_of(path));
  return s;
}

template <typename T>
reference::DiscreteSectorSpec<T> read_discrete_sector_spec(const Json& j, const std::string& path) {
  reject_unknown_fields(j, {"law", "A", "B", "Q", "Ts", "r", "Kd", "alpha"}, path);
  check_state_dimension(j, path);
  using S = reference::DiscreteSectorSpec<T>;
  S s;
  read_matrices<T>(j, path, s, {{"A", &S::A}, {"B", &S::B}, {"Q", &S::Q}});
  read_scalars<T>(j, path, s, {{"Ts", &S::Ts}, {"r", &S::r}, {"Kd", &S::Kd}});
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
  using M = reference::MotorParams<T>;
  M m;
  read_scalars<T>(j, path, m,
                  {{"Rs", &M::Rs}, {"Ls", &M::Ls}, {"M", &M::M}, {"Rr", &M::Rr}, {"Lr", &M::Lr}, {"np", &M::np},
                   {"J", &M::J}});
  if (const Json* f = optional(j, "f", path)) m.f = read_scalar<T>(*f, join_path(path, "f"));
  reference::validate(m, prefix_of(path));
  return m;
}

template <typename T>
reference::BlockControlSpec<T> read_block_control_spec(const Json& j, const std::string& path) {
  reject_unknown_fields(j, {"law", "motor", "T", "k1", "k2", "u0", "g", "l1", "l2", "mode"}, path);
  using S = reference::BlockControlSpec<T>;
  S s;
  s.motor = read_motor<T>(require(j, "motor", path), join_path(path, "motor"));
  read_scalars<T>(j, path, s,
                  {{"T", &S::T_s}, {"k1", &S::k1}, {"k2", &S::k2}, {"u0", &S::u0}, {"g", &S::g}, {"l1", &S::l1},
                   {"l2", &S::l2}});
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
