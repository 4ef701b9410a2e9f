#pragma once

#include <QStringList>

namespace cicerone::cli {

/// Each command takes the program's arguments without the command word; returns the exit code.
int runReplay(const QStringList& args);
int runSimulate(const QStringList& args);
int runSlam(const QStringList& args);
int runPeople(const QStringList& args);
int runFloorPlan(const QStringList& args);
int runSession(const QStringList& args);
int runExport(const QStringList& args);
int runExhibit(const QStringList& args);
int runMosaic(const QStringList& args);
int runTexture(const QStringList& args);

}  // namespace cicerone::cli
