#pragma once
// metrics.json's "localization" object, for trials, drives and tracking runs alike.

#include <nlohmann/json.hpp>

#include "autoscan/trial/localization.h"
#include "autoscan/trial/timeline.h"

namespace autoscan::trial {

nlohmann::json LocalizationJson(LocalizationMode mode, const LocalizationError& error,
                                const RegistrationCounts& registrations = {});

/// The belief against the truth at each row (a row without a belief believed the truth).
LocalizationError CompareRows(const std::vector<TimelineRow>& rows);

}  // namespace autoscan::trial
