#include "widgets/vtk_widget.h"

#include <QPainter>
#include <QVBoxLayout>

#include "widgets/vtk_window.h"

namespace cicerone::widgets {

VtkWidget::VtkWidget(QWidget* parent) : QWidget(parent), window_(new VtkWindow) {
  container_ = QWidget::createWindowContainer(window_, this);
  container_->setFocusPolicy(Qt::StrongFocus);
  container_->setMinimumSize(64, 48);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(container_);
  setFocusProxy(container_);
  connect(window_, &VtkWindow::frameRendered, this, &VtkWidget::frameRendered);
}

VtkWidget::~VtkWidget() = default;

vtkRenderWindow* VtkWidget::renderWindow() const { return window_->renderWindow(); }
vtkRenderer* VtkWidget::renderer() const { return window_->renderer(); }
vtkRenderWindowInteractor* VtkWidget::interactor() const { return window_->interactor(); }
void VtkWidget::requestRender() { window_->requestRender(); }
QImage VtkWidget::grabFramebuffer() { return window_->grabFrame(); }
int VtkWidget::framesRendered() const { return window_->framesRendered(); }
double VtkWidget::lastFrameMilliseconds() const { return window_->lastFrameMilliseconds(); }
int VtkWidget::contextInitializations() const { return window_->contextInitializations(); }
void VtkWidget::setDefaultSurfaceFormat() { VtkWindow::setDefaultSurfaceFormat(); }

void VtkWidget::paintEvent(QPaintEvent*) {
  // On screen the native window covers this; a grab() of the widget tree paints it here.
  QPainter painter(this);
  const QImage frame = window_->grabFrame();
  if (frame.isNull()) painter.fillRect(rect(), Qt::black);
  else painter.drawImage(container_->geometry(), frame);
}

}  // namespace cicerone::widgets
