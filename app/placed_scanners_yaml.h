#pragma once

#include <string>
#include <vector>

#include "trackers/cui/scanner_placement.h"

namespace footfall {

/// The scanners the Cui tracker placed by their backgrounds (register_scanners)
/// as YAML: `placed_scanners:`, one flow map per scanner with its sensor name
/// and id, its pose as given and as found ([x_m, y_m, yaw_deg]) and, but for
/// the reference, how well its background matched. Empty text for none.
/// `footfall track cui` appends it to cui_run.yaml, `footfall run` writes it
/// as placed_scanners.yaml (docs/formats.md).
std::string PlacedScannersYaml(const std::vector<ScannerPlacement::Placed>& placed);

}  // namespace footfall
