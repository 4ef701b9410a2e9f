#include "app/simulator_options_cli.h"

namespace cicerone::app_cli {

void addSimulatorOptions(QCommandLineParser& parser) {
  parser.addOption({{"sim", "world"}, "Simulator world: a built-in name (museum, corridor) or a "
                    "world file.", "world", "museum"});
  parser.addOption({"tour", "The curator's tour (default: the world's first).", "name"});
  parser.addOption({"seed", "Random seed of the simulation.", "n", "1"});
  parser.addOption({"lidar", "Laser model: sick (LMS 200, 80 m), sick8 (8 m), hokuyo (URG-04LX).",
                    "model", "sick"});
  parser.addOption({"camera-rate", "Camera frames per second (0 = no camera).", "hz", "5"});
  parser.addOption({"speed", "Speed relative to real time, or 'max'.", "x"});
}

QString worldFrom(const QCommandLineParser& parser) { return parser.value("sim"); }

Result<double> speedFrom(const QCommandLineParser& parser, double fallback) {
  if (!parser.isSet("speed")) return fallback;
  const QString s = parser.value("speed");
  if (s == "max") return 0.0;
  bool ok = false;
  const double v = s.toDouble(&ok);
  if (!ok || v <= 0.0) return Error{"--speed: expected a positive number or 'max', got '" + s.toStdString() + "'"};
  return v;
}

Result<sim::SimulatorOptions> simulatorOptionsFrom(const QCommandLineParser& parser) {
  sim::SimulatorOptions o;
  bool ok = false;
  o.seed = parser.value("seed").toULongLong(&ok);
  if (!ok) return Error{"--seed: expected a whole number, got '" + parser.value("seed").toStdString() + "'"};
  const QString lidar = parser.value("lidar");
  if (lidar == "sick") o.lidar = sim::LidarModel::sickLms200(80.0);
  else if (lidar == "sick8") o.lidar = sim::LidarModel::sickLms200(8.0);
  else if (lidar == "hokuyo") o.lidar = sim::LidarModel::hokuyoUrg04lx();
  else return Error{"--lidar: expected sick, sick8 or hokuyo, got '" + lidar.toStdString() + "'"};
  const double rate = parser.value("camera-rate").toDouble(&ok);
  if (!ok || rate < 0.0) return Error{"--camera-rate: expected a rate in Hz, got '" + parser.value("camera-rate").toStdString() + "'"};
  o.camera.enabled = rate > 0.0;
  if (rate > 0.0) o.camera.rate_hz = rate;
  o.tour = parser.value("tour").toStdString();
  return o;
}

}  // namespace cicerone::app_cli
