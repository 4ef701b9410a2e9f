#include "core/export/trajectory_csv.h"

#include <array>
#include <charconv>

namespace cicerone::exporting {
namespace {

/// Fixed-point, whatever the locale (to_chars never writes a decimal comma).
void appendFixed(std::string& out, double v, int decimals) {
  std::array<char, 400> buffer;  // the largest double in fixed notation has 309 digits
  const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v,
                                 std::chars_format::fixed, decimals);
  out.append(buffer.data(), end.ptr);
}

}  // namespace

std::string trajectoryToCsv(const std::vector<TrajectoryPose>& trajectory) {
  std::string csv = "timestamp,x,y,theta\n";
  for (const auto& p : trajectory) {
    appendFixed(csv, p.timestamp, 6);
    csv += ',';
    appendFixed(csv, p.pose.x(), 6);
    csv += ',';
    appendFixed(csv, p.pose.y(), 6);
    csv += ',';
    appendFixed(csv, p.pose.theta(), 9);
    csv += '\n';
  }
  return csv;
}

}  // namespace cicerone::exporting
