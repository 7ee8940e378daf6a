// JSON specs (docs/cli.md, `imsmc design`) -> validated reference specs.
#ifndef IMSMC_ORACLE_SPEC_IO_HPP
#define IMSMC_ORACLE_SPEC_IO_HPP

#include <string>
#include <variant>

#include "imsmc/oracle/io/json_io.hpp"
#include "imsmc/reference/specs.hpp"

namespace imsmc::oracle {

/// Decimal digits of the reference (MpDyn) for --digits; the CLI enforces this range.
inline constexpr unsigned kDefaultDigits = 50;
inline constexpr unsigned kMinDigits = 10;
inline constexpr unsigned kMaxDigits = 1000;

/// Limits of what the tool accepts (docs/cli.md, "Limits"): a larger state dimension, or a
/// sampling period above these, is an input error (exit 2) before any work.
inline constexpr std::size_t kMaxStateDimension = 16;
inline constexpr double kMaxSectorPeriodSeconds = 10;  ///< Ts of pr_sector_discrete [s]
inline constexpr double kMaxMotorPeriodSeconds = 1;    ///< T of block_control and motor.* ops [s]

/// @throws InputError("out_of_range", field, ...) for a paper-2 period above kMaxMotorPeriodSeconds.
template <typename T>
void check_motor_period(const T& period, const std::string& field);

/// The law named by a spec's "law" field.
enum class Law { kPrSectorContinuous, kPrSectorDiscrete, kBlockControl };

/// Reads and checks "law". `path` names the spec object ("" or "spec").
Law read_law(const Json& spec, const std::string& path = {});
const char* law_name(Law law);

/// Each reader validates with reference::validate (fields named `path.<name>`), and rejects
/// unknown keys so that a misspelt optional field ("alpah") is not silently ignored.
template <typename T>
reference::ContinuousSectorSpec<T> read_continuous_sector_spec(const Json& spec, const std::string& path = {});
template <typename T>
reference::DiscreteSectorSpec<T> read_discrete_sector_spec(const Json& spec, const std::string& path = {});
template <typename T>
reference::MotorParams<T> read_motor(const Json& motor, const std::string& path);
template <typename T>
reference::BlockControlSpec<T> read_block_control_spec(const Json& spec, const std::string& path = {});

template <typename T>
using AnySpec = std::variant<reference::ContinuousSectorSpec<T>, reference::DiscreteSectorSpec<T>,
                             reference::BlockControlSpec<T>>;
template <typename T>
AnySpec<T> read_spec(const Json& spec, const std::string& path = {});

/// Rejects members of `j` not in `allowed` (InputError "unknown_field").
void reject_unknown_fields(const Json& j, std::initializer_list<const char*> allowed,
                           const std::string& path);

}  // namespace imsmc::oracle

#endif  // IMSMC_ORACLE_SPEC_IO_HPP
