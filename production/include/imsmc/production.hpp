// Umbrella header of imsmc::production: every per-step core and the Gains records.
// C++17, header-only, no heap, no exceptions, no RTTI; float and double.
#ifndef IMSMC_PRODUCTION_HPP
#define IMSMC_PRODUCTION_HPP

#include "imsmc/production/version.hpp"
#include "imsmc/production/status.hpp"
#include "imsmc/production/gains.hpp"
#include "imsmc/production/pr_sector_discrete.hpp"
#include "imsmc/production/pr_sector_continuous.hpp"
#include "imsmc/production/block_control.hpp"
#include "imsmc/production/flux_load_observer.hpp"
#include "imsmc/production/motor_discrete.hpp"
#include "imsmc/production/transforms.hpp"
#include "imsmc/production/field_weakening.hpp"

#endif  // IMSMC_PRODUCTION_HPP
