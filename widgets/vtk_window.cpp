#include "widgets/vtk_window.h"

#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFramebufferObject>
#include <QPointer>
#include <QScreen>
#include <QWheelEvent>
#include <cmath>
#include <string>

namespace cicerone::widgets {

namespace {

// VTK names keys like X11 keysyms; only keys the interactor styles care about are mapped.
std::string keySym(const QKeyEvent& e) {
  switch (e.key()) {
    case Qt::Key_Left: return "Left";
    case Qt::Key_Right: return "Right";
    case Qt::Key_Up: return "Up";
    case Qt::Key_Down: return "Down";
    case Qt::Key_PageUp: return "Prior";
    case Qt::Key_PageDown: return "Next";
    case Qt::Key_Home: return "Home";
    case Qt::Key_End: return "End";
    case Qt::Key_Return: return "Return";
    case Qt::Key_Enter: return "KP_Enter";
    case Qt::Key_Escape: return "Escape";
    case Qt::Key_Tab: return "Tab";
    case Qt::Key_Backspace: return "BackSpace";
    case Qt::Key_Delete: return "Delete";
    case Qt::Key_Space: return "space";
    case Qt::Key_Shift: return "Shift_L";
    case Qt::Key_Control: return "Control_L";
    case Qt::Key_Alt: return "Alt_L";
    default: break;
  }
  if (e.key() >= Qt::Key_F1 && e.key() <= Qt::Key_F12) {
    return "F" + std::to_string(e.key() - Qt::Key_F1 + 1);
  }
  const QString text = e.text();
  if (text.size() == 1 && text.at(0).isPrint()) return text.toStdString();
  return {};
}

char keyCode(const QKeyEvent& e) {
  const QString text = e.text();
  if (text.size() != 1) return 0;
  const char c = text.at(0).toLatin1();
  return c;
}

}  // namespace

struct VtkWindow::Impl {
  explicit Impl(VtkWindow* owner) : self(owner) {}

  VtkWindow* self;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;

  // The context VTK's graphics resources live in, and the surface Qt makes it current on.
  QPointer<QOpenGLContext> context;
  QSurface* surface = nullptr;
  QMetaObject::Connection context_connection;

  bool needs_render = true;
  bool in_paint = false;
  int frames = 0;
  int context_inits = 0;
  double last_frame_ms = 0.0;
  QElapsedTimer frame_timer;
  int wheel_accumulator = 0;

  void onWindowEvent(vtkObject*, unsigned long event_id, void* call_data) {
    switch (event_id) {
      case vtkCommand::WindowMakeCurrentEvent:
        // Only if not current: making it current again mid-render would disturb the
        // framebuffer bindings VTK's state cache relies on.
        if (context && surface && QOpenGLContext::currentContext() != context) {
          context->makeCurrent(surface);
        }
        break;
      case vtkCommand::WindowIsCurrentEvent:
        *static_cast<bool*>(call_data) =
            context && QOpenGLContext::currentContext() == context.data();
        break;
      case vtkCommand::WindowFrameEvent:
        // A render outside paintGL (someone called Render() directly): show its result.
        if (!in_paint) {
          needs_render = false;
          self->update();
        }
        break;
      case vtkCommand::StartEvent:
        frame_timer.start();
        break;
      case vtkCommand::EndEvent:
        ++frames;
        last_frame_ms = double(frame_timer.nsecsElapsed()) * 1e-6;
        emit self->frameRendered();
        break;
      default:
        break;
    }
  }

  // The interactor style asks for renders; turn them into a scheduled paint.
  void onInteractorRender(vtkObject*, unsigned long, void*) {
    needs_render = true;
    self->update();
  }

  // Styles call ExitCallback on 'q'/'e'; with an observer it never terminates anything.
  void onExit(vtkObject*, unsigned long, void*) {}

  void setMouseInfo(const QPointF& pos, Qt::KeyboardModifiers modifiers, int repeat = 0) {
    const double dpr = self->devicePixelRatio();
    interactor->SetEventInformationFlipY(int(std::lround(pos.x() * dpr)),
                                         int(std::lround(pos.y() * dpr)),
                                         (modifiers & Qt::ControlModifier) ? 1 : 0,
                                         (modifiers & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
    interactor->SetAltKey((modifiers & Qt::AltModifier) ? 1 : 0);
  }
};

VtkWindow::VtkWindow() : QOpenGLWindow(QOpenGLWindow::NoPartialUpdate), impl_(std::make_unique<Impl>(this)) {
  setFormat(defaultFormat());
  auto& w = *impl_->window;
  w.SetReadyForRendering(false);  // until a context exists (initializeGL)
  w.SetOwnContext(false);
  w.SetFrameBlitModeToNoBlit();   // paintGL blits into the window itself
  w.SetMultiSamples(0);           // 2-4x per frame on the software renderer
  w.AddRenderer(impl_->renderer);
  for (unsigned long id : {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent,
                           vtkCommand::WindowFrameEvent, vtkCommand::StartEvent,
                           vtkCommand::EndEvent}) {
    w.AddObserver(id, impl_.get(), &Impl::onWindowEvent);
  }

  auto& iren = *impl_->interactor;
  iren.SetRenderWindow(impl_->window);
  iren.SetInteractorStyle(impl_->style);
  iren.EnableRenderOff();  // renders happen in paintGL only
  iren.AddObserver(vtkCommand::RenderEvent, impl_.get(), &Impl::onInteractorRender);
  iren.AddObserver(vtkCommand::ExitEvent, impl_.get(), &Impl::onExit);
  iren.Initialize();
}

VtkWindow::~VtkWindow() {
  // Our members die before QOpenGLWindow destroys the context: release VTK's resources now.
  cleanupContext();
}

vtkRenderWindow* VtkWindow::renderWindow() const { return impl_->window; }
vtkRenderer* VtkWindow::renderer() const { return impl_->renderer; }
vtkRenderWindowInteractor* VtkWindow::interactor() const { return impl_->interactor; }

void VtkWindow::requestRender() {
  impl_->needs_render = true;
  update();
}

int VtkWindow::framesRendered() const { return impl_->frames; }
double VtkWindow::lastFrameMilliseconds() const { return impl_->last_frame_ms; }
int VtkWindow::contextInitializations() const { return impl_->context_inits; }

QSurfaceFormat VtkWindow::defaultFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  // VTK renders into its own framebuffer with its own depth buffer; the window needs little.
  format.setDepthBufferSize(8);
  format.setStencilBufferSize(0);
  format.setSamples(0);  // multisampling, if ever, belongs on VTK's side
  return format;
}

void VtkWindow::setDefaultSurfaceFormat() { QSurfaceFormat::setDefaultFormat(defaultFormat()); }

void VtkWindow::initializeGL() {
  impl_->context = context();
  impl_->surface = this;
  impl_->context_connection = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this,
                                      &VtkWindow::cleanupContext, Qt::UniqueConnection);
  auto& w = *impl_->window;
  w.SetOwnContext(false);
  w.SetFrameBlitModeToNoBlit();
  w.SetForceMaximumHardwareLineWidth(1);
  w.SetReadyForRendering(true);
  w.SetMapped(1);
  w.OpenGLInitContext();  // loads GL entry points and VTK's state for the new context
  impl_->needs_render = true;
  ++impl_->context_inits;
}

void VtkWindow::cleanupContext() {
  if (!impl_->context) return;
  makeCurrent();
  impl_->window->Finalize();
  impl_->window->SetReadyForRendering(false);
  doneCurrent();
  disconnect(impl_->context_connection);
  impl_->context = nullptr;
  impl_->surface = nullptr;
}

void VtkWindow::resizeGL(int, int) {
  const double dpr = devicePixelRatio();
  const int w = int(std::lround(width() * dpr));
  const int h = int(std::lround(height() * dpr));
  impl_->interactor->UpdateSize(w, h);  // resizes the render window too
  if (QScreen* s = screen()) {
    impl_->window->SetScreenSize(int(std::lround(s->size().width() * dpr)),
                                 int(std::lround(s->size().height() * dpr)));
  }
  impl_->window->SetDPI(int(std::lround(72 * dpr)));
  impl_->needs_render = true;
}

void VtkWindow::renderIfNeeded() {
  if (!impl_->context || !impl_->needs_render) return;
  // VTK expects GL_LEQUAL; Qt leaves GL_LESS. VTK records the real GL state before rendering.
  context()->functions()->glDepthFunc(GL_LEQUAL);
  impl_->in_paint = true;
  impl_->window->Render();
  impl_->in_paint = false;
  impl_->needs_render = false;
  // Something during the render (an event loop, a progress bar) may have switched contexts.
  if (QOpenGLContext::currentContext() != context()) makeCurrent();
}

void VtkWindow::paintGL() {
  QOpenGLExtraFunctions* f = context()->extraFunctions();
  if (!impl_->context) {
    f->glClearColor(0.f, 0.f, 0.f, 1.f);
    f->glClear(GL_COLOR_BUFFER_BIT);
    return;
  }
  renderIfNeeded();
  const double dpr = devicePixelRatio();
  blitInto(defaultFramebufferObject(), int(std::lround(width() * dpr)),
           int(std::lround(height() * dpr)));
}

QImage VtkWindow::grabFrame() {
  if (!impl_->context || !isExposed()) return {};
  makeCurrent();
  renderIfNeeded();
  const double dpr = devicePixelRatio();
  const int w = int(std::lround(width() * dpr));
  const int h = int(std::lround(height() * dpr));
  QOpenGLFramebufferObject target(w, h);
  blitInto(target.handle(), w, h);
  QImage image = target.toImage();
  image.setDevicePixelRatio(dpr);
  return image.convertToFormat(QImage::Format_RGB32);
}

void VtkWindow::blitInto(unsigned framebuffer, int dst_w, int dst_h) {
  QOpenGLExtraFunctions* f = context()->extraFunctions();
  const int* src = impl_->window->GetSize();
  vtkOpenGLState* state = impl_->window->GetState();
  // Qt may have bound framebuffers since VTK rendered (QOpenGLFramebufferObject does): VTK's
  // cache would then skip binding its own for reading and blit from the wrong one.
  state->ResetFramebufferBindings();
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  const GLenum draw_buffer = framebuffer == 0 ? GL_BACK_LEFT : GL_COLOR_ATTACHMENT0;
  f->glDrawBuffers(1, &draw_buffer);
  // The scissor test clips blits; VTK's state cache must agree with what we change.
  const bool scissor = f->glIsEnabled(GL_SCISSOR_TEST) == GL_TRUE;
  if (scissor) {
    state->vtkglDisable(GL_SCISSOR_TEST);
    f->glDisable(GL_SCISSOR_TEST);
  }
  const bool same_size = src[0] == dst_w && src[1] == dst_h;
  impl_->window->BlitDisplayFramebuffer(0, 0, 0, src[0], src[1], 0, 0, dst_w, dst_h,
                                        GL_COLOR_BUFFER_BIT, same_size ? GL_NEAREST : GL_LINEAR);

  // VTK leaves alpha < 1 where the background is; a compositor would blend it. Clear alpha only.
  GLboolean mask[4];
  f->glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  GLfloat clear[4];
  f->glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  GLint viewport[4];
  f->glGetIntegerv(GL_VIEWPORT, viewport);
  f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  f->glClearColor(0.f, 0.f, 0.f, 1.f);
  f->glViewport(0, 0, dst_w, dst_h);
  f->glClear(GL_COLOR_BUFFER_BIT);
  f->glColorMask(mask[0], mask[1], mask[2], mask[3]);
  f->glClearColor(clear[0], clear[1], clear[2], clear[3]);
  f->glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);

  if (scissor) {
    state->vtkglEnable(GL_SCISSOR_TEST);
    f->glEnable(GL_SCISSOR_TEST);
  }
}

bool VtkWindow::event(QEvent* event) {
  switch (event->type()) {
    case QEvent::Enter:
      impl_->interactor->InvokeEvent(vtkCommand::EnterEvent);
      break;
    case QEvent::Leave:
      impl_->interactor->InvokeEvent(vtkCommand::LeaveEvent);
      break;
    default:
      break;
  }
  return QOpenGLWindow::event(event);
}

namespace {

unsigned long pressEventFor(Qt::MouseButton b) {
  switch (b) {
    case Qt::LeftButton: return vtkCommand::LeftButtonPressEvent;
    case Qt::MiddleButton: return vtkCommand::MiddleButtonPressEvent;
    case Qt::RightButton: return vtkCommand::RightButtonPressEvent;
    default: return vtkCommand::NoEvent;
  }
}

unsigned long releaseEventFor(Qt::MouseButton b) {
  switch (b) {
    case Qt::LeftButton: return vtkCommand::LeftButtonReleaseEvent;
    case Qt::MiddleButton: return vtkCommand::MiddleButtonReleaseEvent;
    case Qt::RightButton: return vtkCommand::RightButtonReleaseEvent;
    default: return vtkCommand::NoEvent;
  }
}

}  // namespace

void VtkWindow::mousePressEvent(QMouseEvent* event) {
  const unsigned long id = pressEventFor(event->button());
  if (id == vtkCommand::NoEvent) return QOpenGLWindow::mousePressEvent(event);
  impl_->setMouseInfo(event->position(), event->modifiers());
  impl_->interactor->InvokeEvent(id);
  event->accept();
}

void VtkWindow::mouseDoubleClickEvent(QMouseEvent* event) {
  const unsigned long id = pressEventFor(event->button());
  if (id == vtkCommand::NoEvent) return QOpenGLWindow::mouseDoubleClickEvent(event);
  impl_->setMouseInfo(event->position(), event->modifiers(), 1);  // repeat count marks it
  impl_->interactor->InvokeEvent(id);
  event->accept();
}

void VtkWindow::mouseReleaseEvent(QMouseEvent* event) {
  const unsigned long id = releaseEventFor(event->button());
  if (id == vtkCommand::NoEvent) return QOpenGLWindow::mouseReleaseEvent(event);
  impl_->setMouseInfo(event->position(), event->modifiers());
  impl_->interactor->InvokeEvent(id);
  event->accept();
}

void VtkWindow::mouseMoveEvent(QMouseEvent* event) {
  impl_->setMouseInfo(event->position(), event->modifiers());
  impl_->interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
  event->accept();
}

void VtkWindow::wheelEvent(QWheelEvent* event) {
  impl_->setMouseInfo(event->position(), event->modifiers());
  // Touchpads send small deltas: accumulate into whole steps of 120 (one notch).
  impl_->wheel_accumulator += event->angleDelta().y();
  while (impl_->wheel_accumulator >= 120) {
    impl_->interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent);
    impl_->wheel_accumulator -= 120;
  }
  while (impl_->wheel_accumulator <= -120) {
    impl_->interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent);
    impl_->wheel_accumulator += 120;
  }
  event->accept();
}

void VtkWindow::forwardKey(QKeyEvent* event, bool press) {
  const std::string sym = keySym(*event);
  const Qt::KeyboardModifiers m = event->modifiers();
  impl_->interactor->SetKeyEventInformation((m & Qt::ControlModifier) ? 1 : 0,
                                            (m & Qt::ShiftModifier) ? 1 : 0, keyCode(*event),
                                            event->isAutoRepeat() ? 1 : 0,
                                            sym.empty() ? nullptr : sym.c_str());
  impl_->interactor->SetAltKey((m & Qt::AltModifier) ? 1 : 0);
  impl_->interactor->InvokeEvent(press ? vtkCommand::KeyPressEvent : vtkCommand::KeyReleaseEvent);
  if (press && keyCode(*event) != 0) impl_->interactor->InvokeEvent(vtkCommand::CharEvent);
  event->accept();
}

void VtkWindow::keyPressEvent(QKeyEvent* event) { forwardKey(event, true); }

void VtkWindow::keyReleaseEvent(QKeyEvent* event) { forwardKey(event, false); }

}  // namespace cicerone::widgets
