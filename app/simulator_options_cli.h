#pragma once

#include <QCommandLineParser>
#include <QString>

#include "core/common/result.h"
#include "core/sim/simulator.h"

namespace cicerone::app_cli {

/// The simulator options shared by the GUI and the command-line tool:
/// --sim WORLD, --tour NAME, --seed N, --lidar sick|sick8|hokuyo, --camera-rate HZ, --speed X.
void addSimulatorOptions(QCommandLineParser& parser);
Result<sim::SimulatorOptions> simulatorOptionsFrom(const QCommandLineParser& parser);
QString worldFrom(const QCommandLineParser& parser);
/// --speed: a factor, or "max" for as fast as possible (returned as 0). Default: `fallback`.
Result<double> speedFrom(const QCommandLineParser& parser, double fallback);

}  // namespace cicerone::app_cli
