#include "core/io/carmen_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <system_error>
#include <utility>

#include "core/io/line_source.h"

namespace cicerone::io {
namespace {

// kLaserRangeMin (header): no laser of that era measures closer than a few centimetres.
// kDefaultLaserMaxRange (header): the SICK LMS of those logs reports a miss as 81.83 m (Intel)
// or as a configured limit such as 50 m (ACES); real returns stay well below 80 m.
// Longest piece of a bad token repeated in an error message.
constexpr std::size_t kMaxShownChars = 32;

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

void splitFields(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  const char* p = line.data();
  const char* const end = p + line.size();
  while (p < end) {
    while (p < end && isBlank(*p)) ++p;
    if (p == end) break;
    const char* start = p;
    while (p < end && !isBlank(*p)) ++p;
    out.emplace_back(start, std::size_t(p - start));
  }
}

/// The token as it can be shown in a message: quoted, shortened, control bytes escaped.
std::string shown(std::string_view token) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string s = "'";
  for (std::size_t i = 0; i < token.size() && i < kMaxShownChars; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      s += char(c);
    } else {
      s += "\\x";
      s += kHex[c >> 4];
      s += kHex[c & 0xf];
    }
  }
  if (token.size() > kMaxShownChars) s += "...";
  s += "'";
  return s;
}

enum class NumberStatus { kOk, kNotANumber, kOutOfRange };

/// The whole token as a number. A leading '+' is accepted (hand-edited logs), unlike from_chars.
template <typename T>
NumberStatus toNumber(std::string_view token, T& value) {
  const char* first = token.data();
  const char* last = first + token.size();
  if (first < last && *first == '+' && last - first > 1 && first[1] != '-' && first[1] != '+') {
    ++first;
  }
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ptr != last || first == last) return NumberStatus::kNotANumber;
  if (ec == std::errc::invalid_argument) return NumberStatus::kNotANumber;
  if (ec == std::errc::result_out_of_range) return NumberStatus::kOutOfRange;
  return NumberStatus::kOk;
}

/// Reads the fields of one line, remembering the first thing that is wrong with it.
class FieldReader {
 public:
  FieldReader(std::string_view type, const std::vector<std::string_view>& fields)
      : type_(type), fields_(fields) {}

  bool failed() const { return !error_.empty(); }
  Error error() const { return Error{error_}; }
  std::size_t size() const { return fields_.size(); }

  void fail(const std::string& what) {
    if (error_.empty()) error_ = std::string(type_) + ": " + what;
  }
  void expectCount(std::size_t expected) {
    if (fields_.size() != expected) {
      fail("expected " + std::to_string(expected) + " fields, found " +
           std::to_string(fields_.size()));
    }
  }
  void expectAtLeast(std::size_t expected) {
    if (fields_.size() < expected) {
      fail("expected at least " + std::to_string(expected) + " fields, found " +
           std::to_string(fields_.size()));
    }
  }

  /// Field `i` (0 = the message name) as a finite double.
  double real(std::size_t i, const char* name) {
    if (failed()) return 0.0;
    double v = 0.0;
    const NumberStatus st = toNumber(fields_[i], v);
    if (st == NumberStatus::kNotANumber) {
      fail(where(i, name) + " is not a number: " + shown(fields_[i]));
    } else if (st == NumberStatus::kOutOfRange) {
      fail(where(i, name) + " is out of range: " + shown(fields_[i]));
    } else if (!std::isfinite(v)) {
      fail(where(i, name) + " is not finite: " + shown(fields_[i]));
    }
    return v;
  }

  /// A range reading: NaN and infinity are kept (they mean "no return" downstream); a value too
  /// large or too small for a float becomes +inf, which is "no return" as well.
  float range(std::size_t i, std::size_t beam) {
    if (failed()) return 0.0f;
    float v = 0.0f;
    const NumberStatus st = toNumber(fields_[i], v);
    if (st == NumberStatus::kNotANumber) {
      fail(where(i, nullptr) + " (reading " + std::to_string(beam + 1) +
           ") is not a number: " + shown(fields_[i]));
    } else if (st == NumberStatus::kOutOfRange) {
      v = std::numeric_limits<float>::infinity();
    }
    return v;
  }

  /// A count such as the number of readings: a non-negative integer.
  std::size_t count(std::size_t i, const char* name) {
    if (failed()) return 0;
    long long v = 0;
    const NumberStatus st = toNumber(fields_[i], v);
    if (st != NumberStatus::kOk) {
      fail(where(i, name) + " is not an integer: " + shown(fields_[i]));
      return 0;
    }
    if (v < 0) {
      fail("negative " + std::string(name) + ": " + std::to_string(v));
      return 0;
    }
    return std::size_t(v);
  }

 private:
  static std::string where(std::size_t i, const char* name) {
    std::string s = "field " + std::to_string(i + 1);
    if (name) s += std::string(" (") + name + ")";
    return s;
  }

  std::string_view type_;
  const std::vector<std::string_view>& fields_;
  std::string error_;
};

/// The configured max range for a laser, if the log's PARAM lines give a usable one.
float maxRangeFromParams(const std::map<std::string, std::string>& params, bool rear) {
  static const char* const kFront[] = {"robot_front_laser_max", "laser_front_laser_max_range",
                                       "robot_frontlaser_max"};
  static const char* const kRear[] = {"robot_rear_laser_max", "laser_rear_laser_max_range",
                                      "robot_rearlaser_max"};
  if (params.empty()) return kDefaultLaserMaxRange;
  for (const char* key : rear ? kRear : kFront) {
    const auto it = params.find(key);
    if (it == params.end()) continue;
    float v = 0.0f;
    if (toNumber(std::string_view(it->second), v) == NumberStatus::kOk && std::isfinite(v) &&
        v > 0.0f) {
      return v;
    }
  }
  return kDefaultLaserMaxRange;
}

Result<std::optional<sensors::Message>> parseFlaser(
    std::string_view type, const std::vector<std::string_view>& f,
    const std::map<std::string, std::string>& params) {
  FieldReader r(type, f);
  r.expectAtLeast(2);
  const std::size_t n = r.count(1, "number of readings");
  if (r.failed()) return r.error();
  // n + 11 cannot overflow: n came from a long long.
  r.expectCount(n + 11);
  if (r.failed()) return r.error();

  const bool rear = type == "RLASER";
  sensors::LaserScan scan;
  scan.sensor = rear ? "rear" : "front";
  // The CARMEN convention: 180 deg from -90 deg, right to left (see the header).
  scan.angle_min = float(-std::numbers::pi / 2.0);
  if (n >= 2) {
    scan.angle_increment = float(n % 2 == 0 ? std::numbers::pi / double(n)
                                            : std::numbers::pi / double(n - 1));
  }
  scan.range_min = kLaserRangeMin;
  scan.range_max = maxRangeFromParams(params, rear);
  scan.ranges.resize(n);
  for (std::size_t i = 0; i < n; ++i) scan.ranges[i] = r.range(2 + i, i);
  const std::size_t p = 2 + n;
  const double lx = r.real(p, "x"), ly = r.real(p + 1, "y"), lt = r.real(p + 2, "theta");
  const double ox = r.real(p + 3, "odom_x"), oy = r.real(p + 4, "odom_y"),
               ot = r.real(p + 5, "odom_theta");
  scan.timestamp = r.real(p + 6, "ipc_timestamp");
  r.real(p + 8, "logger_timestamp");
  if (r.failed()) return r.error();
  scan.has_odometry_pose = true;
  scan.odometry_pose = geometry::Pose2(ox, oy, ot);
  scan.T_base_laser = scan.odometry_pose.between(geometry::Pose2(lx, ly, lt));
  return std::optional<sensors::Message>(std::move(scan));
}

Result<std::optional<sensors::Message>> parseRobotLaser(std::string_view type,
                                                        const std::vector<std::string_view>& f) {
  FieldReader r(type, f);
  r.expectAtLeast(24);
  const std::size_t n = r.count(8, "number of readings");
  if (r.failed()) return r.error();
  r.expectAtLeast(n + 24);
  const std::size_t k = r.count(9 + n, "number of remissions");
  if (r.failed()) return r.error();
  r.expectCount(n + k + 24);
  if (r.failed()) return r.error();

  sensors::LaserScan scan;
  r.real(1, "laser_type");
  const double start_angle = r.real(2, "start_angle");
  r.real(3, "fov");
  const double resolution = r.real(4, "angular_res");
  const double max_range = r.real(5, "max_range");
  r.real(6, "accuracy");
  r.real(7, "remission_mode");
  scan.angle_min = float(start_angle);
  scan.angle_increment = float(resolution);
  scan.range_min = kLaserRangeMin;
  // A log that records no usable limit falls back to the same default as FLASER.
  scan.range_max = max_range > 0.0 ? float(max_range) : kDefaultLaserMaxRange;
  scan.ranges.resize(n);
  for (std::size_t i = 0; i < n; ++i) scan.ranges[i] = r.range(9 + i, i);
  for (std::size_t i = 0; i < k; ++i) r.range(10 + n + i, i);  // remissions: checked, unused
  const std::size_t p = 10 + n + k;
  const double lx = r.real(p, "laser_x"), ly = r.real(p + 1, "laser_y"),
               lt = r.real(p + 2, "laser_theta");
  const double rx = r.real(p + 3, "robot_x"), ry = r.real(p + 4, "robot_y"),
               rt = r.real(p + 5, "robot_theta");
  r.real(p + 6, "laser_tv");
  r.real(p + 7, "laser_rv");
  r.real(p + 8, "forward_safety_dist");
  r.real(p + 9, "side_safety_dist");
  r.real(p + 10, "turn_axis");
  scan.timestamp = r.real(p + 11, "ipc_timestamp");
  r.real(p + 13, "logger_timestamp");
  if (r.failed()) return r.error();
  scan.has_odometry_pose = true;
  scan.odometry_pose = geometry::Pose2(rx, ry, rt);
  scan.T_base_laser = scan.odometry_pose.between(geometry::Pose2(lx, ly, lt));
  return std::optional<sensors::Message>(std::move(scan));
}

Result<std::optional<sensors::Message>> parseOdom(std::string_view type,
                                                  const std::vector<std::string_view>& f) {
  FieldReader r(type, f);
  r.expectCount(10);
  if (r.failed()) return r.error();
  sensors::Odometry odom;
  const double x = r.real(1, "x"), y = r.real(2, "y"), theta = r.real(3, "theta");
  odom.linear_velocity = r.real(4, "tv");
  odom.angular_velocity = r.real(5, "rv");
  r.real(6, "accel");
  odom.timestamp = r.real(7, "ipc_timestamp");
  r.real(9, "logger_timestamp");
  if (r.failed()) return r.error();
  odom.pose = geometry::Pose2(x, y, theta);
  return std::optional<sensors::Message>(odom);
}

bool isMessageName(std::string_view name) {
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '-';
  });
}

class CarmenFileReader : public CarmenReader {
 public:
  CarmenFileReader(std::string path, std::unique_ptr<LineSource> source)
      : path_(std::move(path)), source_(std::move(source)) {}

  bool next(sensors::Message& out) override {
    std::string_view line;
    bool terminated = true;
    while (!done_ && source_->next(line, terminated)) {
      ++lines_;
      auto parsed = parseCarmenLine(line, params_);
      if (!parsed.ok()) {
        std::string message = parsed.error().message;
        if (!terminated) message += " (last line, no newline at the end: truncated?)";
        issues_.push_back({path_, lines_, std::move(message)});
        continue;
      }
      if (parsed.value()) {
        out = std::move(*parsed.value());
        return true;
      }
    }
    if (!done_) {
      done_ = true;
      if (!source_->readError().empty()) {
        issues_.push_back({path_, std::max<std::size_t>(lines_, 1), source_->readError()});
      }
    }
    return false;
  }
  const std::vector<LogIssue>& issues() const override { return issues_; }
  const std::map<std::string, std::string>& params() const override { return params_; }
  std::size_t linesRead() const override { return lines_; }

 private:
  std::string path_;
  std::unique_ptr<LineSource> source_;
  std::vector<LogIssue> issues_;
  std::map<std::string, std::string> params_;
  std::size_t lines_ = 0;
  bool done_ = false;
};

/// See readCarmenLog: finds a laser's fixed "no return" reading below the default max range.
void applyDetectedMaxRange(CarmenLog& log) {
  struct Extreme {
    float max = -std::numeric_limits<float>::infinity();
    std::size_t at_max = 0;
    std::size_t valid = 0;
  };
  std::map<std::string, Extreme> extremes;
  for (const auto& m : log.messages) {
    const auto* scan = std::get_if<sensors::LaserScan>(&m);
    if (!scan || scan->range_max != kDefaultLaserMaxRange) continue;
    Extreme& e = extremes[scan->sensor];
    for (std::size_t i = 0; i < scan->ranges.size(); ++i) {
      if (!scan->isValid(i)) continue;
      const float r = scan->ranges[i];
      ++e.valid;
      if (r > e.max) {
        e.max = r;
        e.at_max = 1;
      } else if (r == e.max) {
        ++e.at_max;
      }
    }
  }
  for (const auto& [sensor, e] : extremes) {
    if (e.at_max >= kMinSentinelCount && e.at_max * 1000 >= e.valid) {
      log.detected_max_range[sensor] = e.max;
    }
  }
  if (log.detected_max_range.empty()) return;
  for (auto& m : log.messages) {
    auto* scan = std::get_if<sensors::LaserScan>(&m);
    if (!scan || scan->range_max != kDefaultLaserMaxRange) continue;
    const auto it = log.detected_max_range.find(scan->sensor);
    if (it != log.detected_max_range.end()) scan->range_max = it->second;
  }
}

}  // namespace

std::string LogIssue::toString() const {
  return file + ":" + std::to_string(line) + ": " + message;
}

Result<std::optional<sensors::Message>> parseCarmenLine(
    std::string_view line, std::map<std::string, std::string>& params) {
  using Parsed = Result<std::optional<sensors::Message>>;
  std::size_t first = 0;
  while (first < line.size() && isBlank(line[first])) ++first;
  if (first == line.size() || line[first] == '#') return Parsed(std::nullopt);

  // Reused between calls: a log has tens of thousands of lines of ~200 fields.
  thread_local std::vector<std::string_view> fields;
  splitFields(line.substr(first), fields);
  const std::string_view type = fields[0];

  if (type == "FLASER" || type == "RLASER") return parseFlaser(type, fields, params);
  if (type == "ODOM") return parseOdom(type, fields);
  if (type == "ROBOTLASER1") return parseRobotLaser(type, fields);
  if (type == "PARAM") {
    if (fields.size() < 3) {
      return Error{"PARAM: expected a name and a value, found " +
                   std::to_string(fields.size() - 1) + " field(s)"};
    }
    params[std::string(fields[1])] = std::string(fields[2]);
    return Parsed(std::nullopt);
  }
  if (!isMessageName(type)) return Error{"not a CARMEN message name: " + shown(type)};
  return Parsed(std::nullopt);  // SYNC, TRUEPOS, NMEA-GGA, ...: not used
}

Result<std::unique_ptr<CarmenReader>> CarmenReader::open(const std::string& path) {
  auto source = LineSource::open(path);
  if (!source.ok()) return source.error();
  return std::unique_ptr<CarmenReader>(
      std::make_unique<CarmenFileReader>(path, std::move(source.value())));
}

Result<CarmenLog> readCarmenLog(const std::string& path) {
  auto reader = CarmenReader::open(path);
  if (!reader.ok()) return reader.error();
  CarmenLog log;
  log.path = path;
  sensors::Message message;
  double previous = -std::numeric_limits<double>::infinity();
  while ((*reader)->next(message)) {
    const double t = sensors::timestampOf(message);
    if (t < previous) ++log.out_of_order;
    previous = t;
    log.messages.push_back(std::move(message));
  }
  log.params = (*reader)->params();
  log.issues = (*reader)->issues();
  log.lines = (*reader)->linesRead();
  applyDetectedMaxRange(log);

  if (log.out_of_order > 0) {
    // Sort (time, index) pairs, then move each message into place along the permutation's
    // cycles: cheaper than sorting the variants, and no second 10 MB vector to fault in.
    std::vector<std::pair<double, std::size_t>> order(log.messages.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      order[i] = {sensors::timestampOf(log.messages[i]), i};
    }
    std::stable_sort(order.begin(), order.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<bool> placed(order.size(), false);
    auto& v = log.messages;
    for (std::size_t start = 0; start < v.size(); ++start) {
      if (placed[start] || order[start].second == start) continue;
      sensors::Message held = std::move(v[start]);
      std::size_t j = start;
      for (;;) {
        placed[j] = true;
        const std::size_t from = order[j].second;  // position j receives message `from`
        if (from == start) {
          v[j] = std::move(held);
          break;
        }
        v[j] = std::move(v[from]);
        j = from;
      }
    }
  }
  return log;
}

}  // namespace cicerone::io
