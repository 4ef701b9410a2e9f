// The main window's toolbars: the session's controls, and the safety toolbar (the emergency
// stop, FOLLOW and its state, the guidance buttons) that must always be in sight.
#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QToolBar>
#include <QToolButton>
#include <algorithm>

#include "app/completion_controller.h"
#include "app/main_window.h"
#include "app/session_controller.h"

namespace cicerone::app {

void MainWindow::buildToolbars() {
  auto* tb = addToolBar(tr("Session"));
  tb->setObjectName("toolbar.session");
  tb->setMovable(false);  // dragged before the safety toolbar, it could push the stop out of sight
  session_toolbar_ = tb;
  tb->addActions({start_action_, pause_action_, step_action_, stop_action_});
  tb->addSeparator();
  tb->addWidget(new QLabel(tr(" Speed "), tb));
  speed_box_ = new QComboBox(tb);
  for (double s : {0.25, 0.5, 1.0, 2.0, 5.0, 10.0})
    speed_box_->addItem(QStringLiteral("%1×").arg(s), s);
  speed_box_->addItem(tr("max"), 0.0);
  speed_box_->setCurrentIndex(2);
  speed_box_->setToolTip(tr("Simulation or playback speed relative to real time"));
  connect(speed_box_, &QComboBox::currentIndexChanged, this,
          [this](int i) { session_->setSpeed(speed_box_->itemData(i).toDouble()); });
  tb->addWidget(speed_box_);
  tb->addSeparator();
  tb->addAction(fit_action_);

  // The emergency stop has a toolbar of its own that cannot be closed, moved or hidden. It comes
  // first, and the stop first in it: a toolbar too long for the window hides its last buttons
  // behind "»", and the stop must never be one of them.
  auto* safety = new QToolBar(tr("Safety"), this);
  safety->setObjectName("toolbar.safety");
  safety->setMovable(false);
  safety->setFloatable(false);
  safety->toggleViewAction()->setEnabled(false);
  safety->toggleViewAction()->setVisible(false);
  insertToolBar(tb, safety);
  safety_toolbar_ = safety;
  estop_button_ = new QToolButton(safety);
  estop_button_->setDefaultAction(estop_action_);
  estop_button_->setObjectName("emergencyStopButton");
  estop_button_->setMinimumHeight(34);
  safety->addWidget(estop_button_);
  safety->addSeparator();
  // FOLLOW and its state sit here too: what the robot is doing must always be visible.
  auto* follow_button = new QToolButton(safety);
  follow_button->setDefaultAction(follow_action_);
  follow_button->setObjectName("followButton");
  follow_button->setMinimumHeight(34);
  follow_button->setStyleSheet("QToolButton { font-weight: bold; padding: 4px 12px; }"
                               "QToolButton:checked { background: #2a9d3a; color: white; }");
  safety->addWidget(follow_button);
  follow_state_label_ = new QLabel(safety);
  follow_state_label_->setObjectName("followState");
  // Fixed size: the distance changes 40 times a second and must not relayout the window.
  int widest = 0;
  for (const QString& t : {tr("target #%1 lost · waiting").arg(999), tr("following #%1 · %2 m").arg(999).arg(10.0, 0, 'f', 2),
                           tr("obstacle at %1 m · stopped").arg(10.0, 0, 'f', 2), tr("follow: searching"), tr("emergency stop"),
                           tr("R-node %1 (%2/%3) · %4").arg(999).arg(99).arg(99).arg(tr("blocked, waiting"))})
    widest = std::max(widest, follow_state_label_->fontMetrics().horizontalAdvance(t));
  follow_state_label_->setFixedSize(widest + 30, 26);
  safety->addWidget(follow_state_label_);
  safety->addAction(node_here_action_);
  safety->addAction(node_there_action_);
  safety->addAction(quit_guidance_action_);
  safety->addAction(completion_->action());
  showFollowStatus({});
}

void MainWindow::keepSafetyToolbarFirst() {
  removeToolBar(safety_toolbar_);
  if (toolBarArea(session_toolbar_) == Qt::TopToolBarArea)
    insertToolBar(session_toolbar_, safety_toolbar_);
  else
    addToolBar(Qt::TopToolBarArea, safety_toolbar_);
  safety_toolbar_->show();
}

}  // namespace cicerone::app
