#include "widgets/node_inspector.h"

#include "widgets/node_category_box.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QImage>
#include <QPixmap>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>

#include "core/topology/hybrid_map.h"

namespace cicerone::widgets {

namespace {

QString nodeName(const topology::Node& n) {
  return n.label.empty() ? QStringLiteral("#%1").arg(n.id) : QString::fromStdString(n.label);
}

}  // namespace

NodeInspector::NodeInspector(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  title_ = new QLabel(this);
  title_->setObjectName("nodeTitle");
  QFont bold = title_->font();
  bold.setBold(true);
  title_->setFont(bold);
  pose_ = new QLabel(this);
  pose_->setObjectName("nodePose");
  pose_->setWordWrap(true);
  layout->addWidget(title_);
  layout->addWidget(pose_);

  auto* form = new QFormLayout;
  label_ = new QLineEdit(this);
  label_->setObjectName("nodeLabel");
  category_ = new NodeCategoryBox(this);
  category_->setObjectName("nodeCategory");
  notes_ = new QPlainTextEdit(this);
  notes_->setObjectName("nodeNotes");
  notes_->setFixedHeight(64);
  form->addRow(tr("&Label"), label_);
  form->addRow(tr("&Category"), category_);
  form->addRow(tr("&Notes"), notes_);
  layout->addLayout(form);
  apply_ = new QPushButton(tr("&Apply label"), this);
  apply_->setObjectName("nodeApply");
  delete_ = new QPushButton(tr("&Delete node"), this);
  delete_->setObjectName("nodeDelete");
  auto* row = new QHBoxLayout;
  row->addWidget(apply_);
  row->addWidget(delete_);
  layout->addLayout(row);

  auto* other_row = new QHBoxLayout;
  other_ = new QComboBox(this);
  other_->setObjectName("nodeOther");
  other_->setToolTip(tr("Another node, to merge into this one or to connect with it"));
  merge_ = new QPushButton(tr("&Merge into this"), this);
  merge_->setObjectName("nodeMerge");
  merge_->setToolTip(tr("The other node is the same place: it disappears and this node takes its edges"));
  connect_ = new QPushButton(tr("C&onnect"), this);
  connect_->setObjectName("nodeConnect");
  other_row->addWidget(other_, 1);
  other_row->addWidget(merge_);
  other_row->addWidget(connect_);
  layout->addLayout(other_row);
  views_caption_ = new QLabel(this);
  views_caption_->setObjectName("nodeViewsCaption");
  views_caption_->setWordWrap(true);
  layout->addWidget(views_caption_);
  views_grid_ = new QGridLayout;
  views_grid_->setSpacing(3);
  for (int k = 0; k < 8; ++k) {
    auto* l = new QLabel(this);
    l->setObjectName(QStringLiteral("nodeView%1").arg(k));
    l->setFixedSize(96, 72);
    l->setAlignment(Qt::AlignCenter);
    l->setStyleSheet("background: #202428; color: #9aa; font-size: 8pt;");
    views_grid_->addWidget(l, k / 4, k % 4);
    view_labels_.push_back(l);
  }
  layout->addLayout(views_grid_);
  layout->addStretch(1);

  connect(apply_, &QPushButton::clicked, this, [this] {
    if (node_)
      emit relabelRequested(node_, label_->text().trimmed(),
                            category_->category(), notes_->toPlainText());
  });
  connect(delete_, &QPushButton::clicked, this, [this] {
    if (node_) emit deleteRequested(node_);
  });
  connect(merge_, &QPushButton::clicked, this, [this] {
    if (node_ && otherNode()) emit mergeRequested(node_, otherNode());
  });
  connect(connect_, &QPushButton::clicked, this, [this] {
    if (node_ && otherNode()) emit connectRequested(node_, otherNode());
  });
  refresh();
}

void NodeInspector::setMap(std::shared_ptr<const topology::HybridMap> map) {
  if (map == map_) return;
  map_ = std::move(map);
  if (node_ && (!map_ || !map_->find(node_))) node_ = 0;
  refresh();
}

void NodeInspector::setNode(int id) {
  node_ = id;
  refresh();
}

int NodeInspector::otherNode() const { return other_->currentData().toInt(); }

void NodeInspector::fillOthers() {
  const int keep = otherNode();
  other_->clear();
  if (!map_) return;
  for (const auto& n : map_->nodes())
    if (n.id != node_) other_->addItem(nodeName(n), n.id);
  if (const int i = other_->findData(keep); i >= 0) other_->setCurrentIndex(i);
}

void NodeInspector::refresh() {
  const topology::Node* n = map_ && node_ ? map_->find(node_) : nullptr;
  for (QWidget* w : std::initializer_list<QWidget*>{label_, category_, notes_, apply_, delete_, other_, merge_, connect_})
    w->setEnabled(n != nullptr);
  if (!n) {
    for (QLabel* l : view_labels_) l->setVisible(false);
    views_caption_->clear();
    views_shown_ = nullptr;
    title_->setText(tr("No node selected"));
    pose_->setText(tr("Click a node on the map to see it here; drag it to move it."));
    fields_for_ = 0;
    other_->clear();
    return;
  }
  title_->setText(n->type == topology::NodeType::User ? tr("U-node %1: %2").arg(n->id).arg(nodeName(*n))
                                                       : tr("R-node %1: %2").arg(n->id).arg(nodeName(*n)));
  pose_->setText(tr("x %1 m, y %2 m, heading %3°; made at %4 s%5")
                     .arg(n->pose.x(), 0, 'f', 2)
                     .arg(n->pose.y(), 0, 'f', 2)
                     .arg(n->pose.theta() * 180.0 / M_PI, 0, 'f', 0)
                     .arg(n->created, 0, 'f', 1)
                     .arg(n->corrected_pose ? tr("; placed by you") : QString()));
  // Reload unless she is typing in them (undo and a new snapshot both show through otherwise).
  if (fields_for_ != n->id || !(label_->hasFocus() || notes_->hasFocus())) {
    label_->setText(QString::fromStdString(n->label));
    category_->setCategory(n->category);
    notes_->setPlainText(QString::fromStdString(n->notes));
    fields_for_ = n->id;
  }
  fillOthers();
  showViews(*n);
}

void NodeInspector::showViews(const topology::Node& n) {
  if (views_shown_ == n.views.get() && views_shown_) return;  // thumbnails are costly to remake
  views_shown_ = n.views.get();
  const int images = n.views ? n.views->images() : 0;
  if (!n.views) {
    views_caption_->setText(n.type == topology::NodeType::User
                                ? tr("The robot looks around here: 8 views, every 45°.")
                                : tr("An R-node has only the robot's front view."));
  } else if (n.type == topology::NodeType::Robot && !n.views->complete && n.views->views.size() == 1) {
    views_caption_->setText(images ? tr("The front view from the robot's path (Session → Complete map takes all 8).")
                                   : tr("The front view from the robot's path, without an image."));
  } else {
    views_caption_->setText(tr("Look-around: %1 of 8 views, %2 with an image%3")
                                .arg(n.views->views.size())
                                .arg(images)
                                .arg(n.views->complete ? QString() : tr(" (cut short)")));
  }
  for (std::size_t k = 0; k < view_labels_.size(); ++k) {
    QLabel* l = view_labels_[k];
    const topology::NodeView* v = n.views && k < n.views->views.size() ? &n.views->views[k] : nullptr;
    if (v && v->image && v->image->image) {
      const sensors::RgbImage& rgb = *v->image->image;
      const QImage img(rgb.pixels.data(), rgb.width, rgb.height, 3 * rgb.width, QImage::Format_RGB888);
      l->setPixmap(QPixmap::fromImage(img.scaled(l->size(), Qt::KeepAspectRatio, Qt::SmoothTransformation)));
      l->setToolTip(tr("%1° from where the robot stood").arg(qRound(v->heading * 180.0 / M_PI)));
    } else {
      l->setPixmap({});
      l->setText(v ? tr("%1°: no image").arg(qRound(v->heading * 180.0 / M_PI)) : QString());
      l->setToolTip({});
    }
    l->setVisible(n.type == topology::NodeType::User || v);
  }
}

}  // namespace cicerone::widgets
