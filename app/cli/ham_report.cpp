#include "app/cli/ham_report.h"

#include <cmath>

#include <QJsonArray>
#include <cstdio>

namespace cicerone::cli {
namespace {

QJsonArray pose(const geometry::Pose2& p) { return QJsonArray{p.x(), p.y(), p.theta()}; }

double round4(double v) { return std::round(v * 1e4) / 1e4; }

}  // namespace

QJsonObject hamReportJson(const topology::SessionEvaluation& ev, const topology::RNodeOptions& rules) {
  QJsonArray nodes;
  for (const auto& n : ev.nodes) {
    QJsonObject o{{"id", n.id},
                  {"type", n.type == topology::NodeType::User ? "U" : "R"},
                  {"label", QString::fromStdString(n.label)},
                  {"time", n.created},
                  {"estimate", pose(n.estimate)},
                  {"truth", pose(n.truth)},
                  {"position_error", round4(n.position_error)},
                  {"heading_error", round4(n.heading_error)}};
    if (n.type == topology::NodeType::User) {
      o["made"] = n.at_curator ? "here" : "there";
      o["look_around"] = QJsonObject{{"views", n.views}, {"images", n.images}};
    }
    if (n.revisited) {  // map completion came back to this R-node
      o["revisited"] = *n.revisited;
      o["return_error"] = round4(n.return_error);
      o["look_around"] = QJsonObject{{"views", n.views}, {"images", n.images}};
    }
    if (n.turn) o["at_turn"] = true;
    o["turn_deg"] = std::round(n.turned * 180.0 / M_PI * 10.0) / 10.0;
    nodes.append(o);
  }
  QJsonArray spacings;
  for (const auto& s : ev.spacings) {
    QJsonObject o{{"from", s.from}, {"to", s.to}, {"length", round4(s.length)}, {"within", s.within}};
    if (!s.excuse.empty()) o["allowed_because"] = QString::fromStdString(s.excuse);
    spacings.append(o);
  }
  QJsonArray turns;
  for (const auto& t : ev.turns)
    turns.append(QJsonObject{{"time", t.time},
                             {"at", QJsonArray{t.position.x(), t.position.y()}},
                             {"angle_deg", round4(t.angle * 180.0 / M_PI)},
                             {"node", t.node},
                             {"marginal", t.marginal}});
  return {{"nodes", nodes},
          {"summary",
           QJsonObject{{"u_nodes", ev.u_nodes},
                       {"r_nodes", ev.r_nodes},
                       {"u_mean_position_error", round4(ev.u_mean_error)},
                       {"u_max_position_error", round4(ev.u_max_error)},
                       {"r_mean_position_error", round4(ev.r_mean_error)},
                       {"r_max_position_error", round4(ev.r_max_error)},
                       {"spacing_violations", ev.spacing_violations},
                       {"turns", int(ev.turns.size())},
                       {"turns_missed", ev.turns_missed},
                       {"marginal_turns_missed", ev.marginal_turns_missed}}},
          {"rules",
           QJsonObject{{"min_spacing", rules.min_spacing},
                       {"max_spacing", rules.max_spacing},
                       {"turn_angle_deg", rules.turn_angle * 180.0 / M_PI},
                       {"turn_window", rules.turn_window}}},
          {"spacings", spacings},
          {"turns", turns}};
}

std::string hamSummary(const topology::SessionEvaluation& ev) {
  int within = 0, looked = 0, images = 0;
  double lo = 1e9, hi = 0.0;
  for (const auto& n : ev.nodes)
    if (n.type == topology::NodeType::User) {
      looked += n.views == 8;
      images += n.images;
    }
  for (const auto& s : ev.spacings) {
    within += s.within;
    lo = std::min(lo, s.length);
    hi = std::max(hi, s.length);
  }
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "U-nodes:          %d, position error mean %.3f m, max %.3f m\n"
                "R-nodes:          %d, position error mean %.3f m, max %.3f m\n"
                "spacing:          %d of %zu stretches within 2-3 m (%.2f-%.2f m); %d not allowed by "
                "the rules\n"
                "turns > 20 deg:   %zu, %d without a node (and %d within 2 deg of 20 deg)\n"
                "look-around:      %d of %d U-nodes with all 8 views, %d images\n",
                ev.u_nodes, ev.u_mean_error, ev.u_max_error, ev.r_nodes, ev.r_mean_error,
                ev.r_max_error, within, ev.spacings.size(), ev.spacings.empty() ? 0.0 : lo, hi,
                ev.spacing_violations, ev.turns.size(), ev.turns_missed, ev.marginal_turns_missed, looked,
                ev.u_nodes, images);
  return buf;
}

}  // namespace cicerone::cli
