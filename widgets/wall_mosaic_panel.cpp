#include "widgets/wall_mosaic_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QStringList>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "widgets/wall_mosaic_view.h"

namespace cicerone::widgets {

double medianCornerOffset(const texturing::FaceTexture& face) {
  std::vector<double> d;
  for (const auto& c : face.corner_lines) d.push_back(std::abs(c.u - face.endU(c.end)));
  if (d.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::nth_element(d.begin(), d.begin() + long(d.size() / 2), d.end());
  return d[d.size() / 2];
}

WallMosaicPanel::WallMosaicPanel(QWidget* parent)
    : QWidget(parent),
      summary_(new QLabel),
      side_box_(new QComboBox),
      outlines_(new QCheckBox(tr("Image outlines"))),
      corners_(new QCheckBox(tr("Corner lines"))),
      view_(new WallMosaicView),
      hover_(new QLabel) {
  summary_->setObjectName("mosaicSummary");
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  side_box_->setObjectName("mosaicSide");
  side_box_->addItem(tr("Left face"), int(texturing::FaceSide::Left));
  side_box_->addItem(tr("Right face"), int(texturing::FaceSide::Right));
  side_box_->setToolTip(tr("The face looking to the left or to the right of the wall's direction a → b"));
  outlines_->setObjectName("mosaicOutlines");
  outlines_->setChecked(true);
  outlines_->setToolTip(tr("Where each camera image lies on the wall"));
  corners_->setObjectName("mosaicCorners");
  corners_->setChecked(true);
  corners_->setToolTip(tr("Magenta: vertical lines found in the images where the wall's ends should be; "
                          "cyan, dashed: the ends in the floor plan"));
  hover_->setObjectName("mosaicHover");
  auto* bar = new QHBoxLayout;
  bar->addWidget(side_box_);
  bar->addWidget(outlines_);
  bar->addWidget(corners_);
  bar->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(summary_);
  layout->addLayout(bar);
  layout->addWidget(view_, 1);
  layout->addWidget(hover_);
  connect(side_box_, &QComboBox::currentIndexChanged, this,
          [this](int) { setSide(texturing::FaceSide(side_box_->currentData().toInt())); });
  connect(outlines_, &QCheckBox::toggled, view_, &WallMosaicView::setShowOutlines);
  connect(corners_, &QCheckBox::toggled, view_, &WallMosaicView::setShowCornerLines);
  connect(view_, &WallMosaicView::hovered, this, &WallMosaicPanel::showHover);
  refresh();
}

void WallMosaicPanel::setTextures(std::shared_ptr<const std::vector<texturing::FaceTexture>> faces) {
  faces_ = std::move(faces);
  setWall(wall_);
}

void WallMosaicPanel::setWall(int wall_id) {
  wall_ = wall_id;
  if (!find(wall_, side_)) {
    const auto other = side_ == texturing::FaceSide::Left ? texturing::FaceSide::Right : texturing::FaceSide::Left;
    if (find(wall_, other)) side_ = other;
  }
  refresh();
}

void WallMosaicPanel::setSide(texturing::FaceSide side) {
  side_ = side;
  refresh();
}

const texturing::FaceTexture* WallMosaicPanel::find(int wall, texturing::FaceSide side) const {
  if (!faces_ || wall == 0) return nullptr;
  for (const auto& f : *faces_)
    if (f.wall_id == wall && f.side == side) return &f;
  return nullptr;
}

const texturing::FaceTexture* WallMosaicPanel::face() const { return find(wall_, side_); }

QString WallMosaicPanel::summary() const { return summary_->text(); }

void WallMosaicPanel::refresh() {
  {
    const QSignalBlocker block(side_box_);
    side_box_->setCurrentIndex(side_box_->findData(int(side_)));
  }
  const texturing::FaceTexture* f = face();
  view_->setFace(f);
  hover_->clear();
  if (wall_ == 0) {
    summary_->setText(tr("No wall selected. Click a wall on the map or in the 3D view."));
    return;
  }
  if (!faces_) {
    summary_->setText(tr("Wall %1: the walls are not textured yet (Map > Texture the walls).").arg(wall_));
    return;
  }
  if (!f) {
    summary_->setText(tr("Wall %1, %2 face: no camera image sees it.")
                          .arg(wall_)
                          .arg(side_ == texturing::FaceSide::Left ? tr("left") : tr("right")));
    return;
  }
  QString text = tr("Wall %1, %2 face: %3, %n image(s)", "", int(f->frames.size()))
                     .arg(wall_)
                     .arg(side_ == texturing::FaceSide::Left ? tr("left") : tr("right"))
                     .arg(QString::fromStdString(f->method));
  if (!f->candidates.empty()) {
    // Why this way of placing the images: how well they agreed with each way tried.
    const auto mm = [this](double metres) {
      return std::isfinite(metres) ? tr("%1 mm").arg(1e3 * metres, 0, 'f', 1) : tr("unmeasured");
    };
    const auto figures = [&](const texturing::PlacementCandidate& c) {
      return tr("images agree to %1, %2 cm from their poses").arg(mm(c.misregistration)).arg(100.0 * c.departure, 0, 'f', 1);
    };
    QStringList others;
    QString kept;
    for (const auto& c : f->candidates) {
      if (c.method == f->method) kept = figures(c);
      else others << QStringLiteral("%1: %2").arg(QString::fromStdString(c.method), figures(c));
    }
    text += tr(" (%1; rather than %2)").arg(kept, others.join(QStringLiteral("; ")));
  }
  if (f->quality_pairs > 0 && std::isfinite(f->quality))
    text += tr(", photometric agreement (NCC) %1").arg(f->quality, 0, 'f', 2);
  text += tr(", %1 % of the %2 m² seen textured").arg(100.0 * f->coverage, 0, 'f', 1).arg(f->seen_area, 0, 'f', 1);
  if (f->corner_sightings > 0) {
    const double off = medianCornerOffset(*f);
    text += std::isfinite(off)
                ? tr("; corners: %1 line(s) in %2 sighting(s), median %3 cm off the plan")
                      .arg(f->corner_lines.size())
                      .arg(f->corner_sightings)
                      .arg(100.0 * off, 0, 'f', 1)
                : tr("; corners: no line found in %1 sighting(s)").arg(f->corner_sightings);
  }
  summary_->setText(text + ".");
}

void WallMosaicPanel::showHover(bool inside, texturing::FacePoint p, const std::vector<int>& images) {
  const texturing::FaceTexture* f = face();
  if (!inside || !f) {
    hover_->clear();
    return;
  }
  const double wall_height = f->height() * f->metres_per_pixel_v;
  QString text = tr("%1 m from end a, %2 m above the floor").arg(p.u, 0, 'f', 2).arg(wall_height - p.v, 0, 'f', 2);
  if (!images.empty()) {
    QStringList names;
    for (int k : images) names << QString::number(k + 1);
    text += tr("; images %1").arg(names.join(", "));
  }
  hover_->setText(text);
}

}  // namespace cicerone::widgets
