#pragma once

#include <QJsonObject>
#include <string>

#include "core/topology/session_evaluator.h"

namespace cicerone::cli {

/// report.json's "nodes" and the rule checks of a guided session (issue #5's format): every
/// node with its estimate and truth in the world frame, [x, y, theta] in m and rad.
QJsonObject hamReportJson(const topology::SessionEvaluation& evaluation,
                          const topology::RNodeOptions& rules);
/// A few lines for the terminal.
std::string hamSummary(const topology::SessionEvaluation& evaluation);

}  // namespace cicerone::cli
