#pragma once
// What `freefloat campaign spatial` writes (docs/campaign.md): per-set metrics, a summary beside
// the thesis's spatial numbers, summary.json, and Figure 4.11 (base position, Euler angles and
// joint angles, free-floating against emulated), drawn by gnuplot from data files beside it.
#include <filesystem>

#include "freefloat/experiment/planar_report.hpp"
#include "freefloat/experiment/spatial_campaign.hpp"

namespace freefloat {

/// The thesis's spatial FF over 5 s (its Chapter IV, Figure 4.11): pos_rms, euler_rms, joint_rms.
inline constexpr std::array<double, 3> kThesisSpatial{0.027, 0.136, 0.051};

/// Writes into DIR.partial, then replaces DIR with it. Throws std::runtime_error naming the
/// file that failed.
void writeSpatialReport(const SpatialCampaign& campaign, const SpatialOutcome& outcome,
                        const std::filesystem::path& dir, const ReportOptions& options = {});

}  // namespace freefloat
