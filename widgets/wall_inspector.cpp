#include "widgets/wall_inspector.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <cmath>

#include "core/modeling/floor_plan.h"

namespace cicerone::widgets {

WallInspector::WallInspector(QWidget* parent)
    : QWidget(parent),
      title_(new QLabel),
      length_(new QLabel),
      support_(new QLabel),
      confidence_(new QLabel),
      height_(new QDoubleSpinBox),
      delete_(new QPushButton(tr("Delete wall"))) {
  auto* layout = new QVBoxLayout(this);
  title_->setObjectName("wallTitle");
  QFont bold = title_->font();
  bold.setBold(true);
  title_->setFont(bold);
  layout->addWidget(title_);
  auto* form = new QFormLayout;
  form->addRow(tr("Length"), length_);
  height_->setObjectName("wallHeight");
  height_->setRange(0.1, 30.0);
  height_->setDecimals(2);
  height_->setSingleStep(0.1);
  height_->setSuffix(tr(" m"));
  height_->setKeyboardTracking(false);  // one edit when she is done typing, not one per key
  form->addRow(tr("Height"), height_);
  form->addRow(tr("Support"), support_);
  form->addRow(tr("Confidence"), confidence_);
  layout->addLayout(form);
  delete_->setObjectName("wallDelete");
  layout->addWidget(delete_);
  layout->addStretch(1);
  connect(height_, &QDoubleSpinBox::valueChanged, this, [this](double h) {
    if (wall_) emit heightEdited(wall_, h);
  });
  connect(delete_, &QPushButton::clicked, this, [this] {
    if (wall_) emit deleteRequested(wall_);
  });
  setWall(nullptr);
}

void WallInspector::setWall(const modeling::Wall* wall) {
  wall_ = wall ? wall->id : 0;
  height_->setEnabled(wall);
  delete_->setEnabled(wall);
  if (!wall) {
    title_->setText(tr("No wall selected. Click a wall on the map or in the 3D view."));
    title_->setWordWrap(true);
    length_->clear();
    support_->clear();
    confidence_->clear();
    return;
  }
  title_->setText(tr("Wall %1").arg(wall->id));
  length_->setText(tr("%1 m").arg(wall->length(), 0, 'f', 2));
  {
    const QSignalBlocker block(height_);
    height_->setValue(wall->height);
  }
  support_->setText(wall->support > 0 ? tr("%n scan point(s)", nullptr, wall->support)
                                      : tr("drawn by hand"));
  confidence_->setText(wall->support > 0 ? tr("%1 %").arg(std::lround(100.0 * wall->confidence))
                                         : tr("–"));
}

}  // namespace cicerone::widgets
