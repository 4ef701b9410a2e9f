#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/export/session_results.h"

namespace cicerone::exporting {

/// The session as points in the map frame (z up, metres): the centres of the occupancy map's
/// occupied cells at floor height, or, without a map, the plan's walls sampled every `spacing`
/// metres along their length and height.
std::vector<Eigen::Vector3f> sessionPoints(const SessionResults& results, double spacing = 0.05);

/// A binary little-endian PLY with vertices only (x, y, z floats; red, green, blue bytes), as
/// point-cloud tools (CloudCompare, PCL, MeshLab) read it. Z up: those tools keep the survey's
/// axes. Written by hand: assimp's PLY exporter always writes a face element.
Status writePointCloudPly(const std::vector<Eigen::Vector3f>& points, const std::string& path);

}  // namespace cicerone::exporting
