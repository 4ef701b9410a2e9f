#pragma once

#include <QString>

#include "core/modeling/floor_plan.h"

namespace cicerone::cli {

/// Draws the plan as a PNG in the SVG's frame (walls, corners, openings, scale bar; no title
/// block), for documents and viewers without an SVG renderer. Returns false if the file cannot be
/// written.
bool writeFloorPlanPng(const modeling::FloorPlan& plan, const QString& path, const QString& title,
                       double pixels_per_metre = 40.0);

}  // namespace cicerone::cli
