#include "ui/vtk_gl_widget.h"

#include <QApplication>
#include <QCoreApplication>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QPainter>
#include <QResizeEvent>
#include <QWheelEvent>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLState.h>

namespace drillcal::ui {
namespace {

// VTK's OpenGL2 backend needs at least this version.
constexpr int kMinMajor = 3;
constexpr int kMinMinor = 2;

QString VersionText(const QSurfaceFormat& f) {
  return QStringLiteral("%1.%2").arg(f.majorVersion()).arg(f.minorVersion());
}

bool AtLeast(const QSurfaceFormat& got, int major, int minor) {
  return got.majorVersion() > major || (got.majorVersion() == major && got.minorVersion() >= minor);
}

}  // namespace

QSurfaceFormat VtkSurfaceFormat() {
  QSurfaceFormat f;
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setVersion(kMinMajor, kMinMinor);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  f.setRedBufferSize(8);
  f.setGreenBufferSize(8);
  f.setBlueBufferSize(8);
  f.setAlphaBufferSize(8);
  f.setDepthBufferSize(24);
  f.setStencilBufferSize(8);
  f.setSamples(0);
  return f;
}

void PreInitializeOpenGl(bool share_contexts) {
  QSurfaceFormat::setDefaultFormat(VtkSurfaceFormat());
  QCoreApplication::setAttribute(Qt::AA_ShareOpenGLContexts, share_contexts);
}

QString ProbeOpenGl(const QSurfaceFormat& required) {
  if (qEnvironmentVariableIntValue("DRILLCAL_NO_OPENGL") != 0) {
    return QStringLiteral(
        "The 3D view is switched off (DRILLCAL_NO_OPENGL is set). Unset it and restart to use it.");
  }
  const QString need = VersionText(required);
  QOpenGLContext context;
  context.setFormat(required);
  if (!context.create()) {
    return QCoreApplication::translate(
               "VtkGlWidget",
               "The 3D view needs OpenGL %1, but no OpenGL context can be created on this display "
               "(platform \"%2\"). Install or update the graphics driver; everything else works.")
        .arg(need, QGuiApplication::platformName());
  }
  const QSurfaceFormat got = context.format();
  if (!AtLeast(got, required.majorVersion(), required.minorVersion())) {
    return QCoreApplication::translate(
               "VtkGlWidget",
               "The 3D view needs OpenGL %1, but the graphics driver offers only OpenGL %2. "
               "Install or update the graphics driver; everything else works.")
        .arg(need, VersionText(got));
  }
  QOffscreenSurface surface;
  surface.setFormat(got);
  surface.create();
  if (!surface.isValid() || !context.makeCurrent(&surface)) {
    return QCoreApplication::translate(
               "VtkGlWidget",
               "The 3D view needs OpenGL %1, but the OpenGL context cannot be used on this display "
               "(platform \"%2\"). Install or update the graphics driver; everything else works.")
        .arg(need, QGuiApplication::platformName());
  }
  context.doneCurrent();
  return {};
}

VtkGlWidget::VtkGlWidget(QWidget* parent) : QWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setAttribute(Qt::WA_OpaquePaintEvent);  // the image covers the widget
  setMouseTracking(true);
  setMinimumSize(64, 64);

  render_window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  render_window_->SetOwnContext(false);
  render_window_->SetReadyForRendering(false);
  render_window_->SetFrameBlitModeToNoBlit();  // renderNow blits into fbo_
  render_window_->SetForceMaximumHardwareLineWidth(1);
  render_window_->SetMultiSamples(0);

  interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  interactor_->SetRenderWindow(render_window_);
  // Renders requested by the interactor style become Qt repaints; VTK renders only in renderNow.
  interactor_->EnableRenderOff();
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  interactor_->SetInteractorStyle(style);
  interactor_->Initialize();

  observer_tags_[0] = render_window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, this,
                                                  &VtkGlWidget::onVtkEvent);
  observer_tags_[1] =
      render_window_->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &VtkGlWidget::onVtkEvent);
  observer_tags_[2] = render_window_->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, this,
                                                  &VtkGlWidget::onVtkEvent);
  observer_tags_[3] =
      interactor_->AddObserver(vtkCommand::RenderEvent, this, &VtkGlWidget::onVtkEvent);
}

VtkGlWidget::~VtkGlWidget() {
  if (context_ && makeCurrent()) {
    cleanupContext();
    fbo_.reset();
    context_->doneCurrent();
  }
  render_window_->RemoveObserver(observer_tags_[0]);
  render_window_->RemoveObserver(observer_tags_[1]);
  render_window_->RemoveObserver(observer_tags_[2]);
  interactor_->RemoveObserver(observer_tags_[3]);
  interactor_->SetRenderWindow(nullptr);
}

vtkGenericOpenGLRenderWindow* VtkGlWidget::renderWindow() const { return render_window_; }

vtkGenericRenderWindowInteractor* VtkGlWidget::interactor() const { return interactor_; }

bool VtkGlWidget::makeCurrent() {
  return context_ && surface_ && context_->makeCurrent(surface_.get());
}

void VtkGlWidget::onVtkEvent(vtkObject*, unsigned long event_id, void* call_data) {
  switch (event_id) {
    case vtkCommand::WindowMakeCurrentEvent:
      // VTK calls this many times per render with its own framebuffer bound; only switch when
      // another context is current.
      if (context_ && QOpenGLContext::currentContext() != context_.get()) makeCurrent();
      break;
    case vtkCommand::WindowIsCurrentEvent: {
      bool& current = *static_cast<bool*>(call_data);
      current = context_ && QOpenGLContext::currentContext() == context_.get();
      break;
    }
    case vtkCommand::WindowSupportsOpenGLEvent: {
      int& supported = *static_cast<int*>(call_data);
      supported = context_ && AtLeast(context_->format(), kMinMajor, kMinMinor) ? 1 : 0;
      break;
    }
    case vtkCommand::RenderEvent:
      if (!in_paint_) scheduleRender();
      break;
    default:
      break;
  }
}

void VtkGlWidget::fail(const QString& message) {
  if (!failure_.isEmpty()) return;
  failure_ = message;
  emit openGlFailed(message);
}

bool VtkGlWidget::ensureContext() {
  if (gl_initialized_) return true;
  if (!failure_.isEmpty()) return false;
  context_ = std::make_unique<QOpenGLContext>();
  context_->setFormat(VtkSurfaceFormat());
  if (!context_->create()) {
    fail(tr("The 3D view could not create its OpenGL context. Everything else works."));
    return false;
  }
  if (!AtLeast(context_->format(), kMinMajor, kMinMinor)) {
    fail(tr("The 3D view needs OpenGL %1.%2, but the driver offers only OpenGL %3. "
            "Install or update the graphics driver; everything else works.")
             .arg(kMinMajor)
             .arg(kMinMinor)
             .arg(VersionText(context_->format())));
    return false;
  }
  surface_ = std::make_unique<QOffscreenSurface>();
  surface_->setFormat(context_->format());
  surface_->create();
  if (!surface_->isValid() || !makeCurrent()) {
    fail(tr("The 3D view could not use its OpenGL context. Everything else works."));
    return false;
  }
  render_window_->SetMapped(true);
  render_window_->SetIsCurrent(true);
  render_window_->SetDPI(qRound(72 * devicePixelRatioF()));
  if (!render_window_->InitializeFromCurrentContext()) {
    context_->doneCurrent();
    fail(tr("VTK could not initialise OpenGL in this context. Everything else works."));
    return false;
  }
  gl_initialized_ = true;
  updateSize();
  return true;
}

void VtkGlWidget::cleanupContext() {
  if (!gl_initialized_) return;
  // Called with the context current (the destructor).
  render_window_->SetReadyForRendering(true);
  render_window_->Finalize();
  render_window_->SetReadyForRendering(false);
  gl_initialized_ = false;
}

void VtkGlWidget::updateSize() {
  const qreal dpr = devicePixelRatioF();
  const int w = qMax(1, qRound(width() * dpr));
  const int h = qMax(1, qRound(height() * dpr));
  render_window_->SetDPI(qRound(72 * dpr));
  interactor_->UpdateSize(w, h);  // also sizes the render window
  interactor_->InvokeEvent(vtkCommand::ConfigureEvent, nullptr);
}

void VtkGlWidget::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  dirty_ = true;
  if (gl_initialized_) updateSize();
}

void VtkGlWidget::renderNow() {
  if (!ensureContext() || !makeCurrent()) return;
  updateSize();
  const int w = render_window_->GetSize()[0];
  const int h = render_window_->GetSize()[1];
  if (!fbo_ || fbo_->size() != QSize(w, h)) {
    fbo_.reset();
    fbo_ = std::make_unique<QOpenGLFramebufferObject>(w, h);
  }
  vtkOpenGLState* state = render_window_->GetState();
  state->Reset();  // the context is VTK's alone, but Qt's FBO class bound its own objects
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);

  in_paint_ = true;
  render_window_->SetReadyForRendering(true);
  render_window_->Render();
  render_window_->SetReadyForRendering(false);
  in_paint_ = false;

  makeCurrent();
  state->PushDrawFramebufferBinding();
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_->handle());
  render_window_->BlitDisplayFramebuffer(0, 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT,
                                         GL_NEAREST);
  // VTK leaves the background's alpha at 0: make the image opaque before it is read back (a
  // premultiplied read would turn the background black).
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  state->vtkglClearColor(0.0, 0.0, 0.0, 1.0);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->PopDrawFramebufferBinding();
  state->Pop();
  image_ = fbo_->toImage().convertToFormat(QImage::Format_RGB32);  // opaque, top row first
  image_.setDevicePixelRatio(devicePixelRatioF());
  context_->doneCurrent();
  dirty_ = false;
  ++render_count_;
}

void VtkGlWidget::scheduleRender() {
  dirty_ = true;
  update();
}

QImage VtkGlWidget::grabFramebuffer() {
  if (dirty_ || image_.isNull()) renderNow();
  return image_;
}

void VtkGlWidget::paintEvent(QPaintEvent*) {
  if (dirty_ || image_.isNull()) renderNow();
  QPainter p(this);
  if (image_.isNull()) {
    p.fillRect(rect(), QColor(128, 128, 128));
    return;
  }
  p.drawImage(QRectF(rect()), image_);
}

void VtkGlWidget::setEventInformation(const QPointF& pos_logical, Qt::KeyboardModifiers mods,
                                      int repeat) {
  const qreal dpr = devicePixelRatioF();
  interactor_->SetEventInformationFlipY(
      qRound(pos_logical.x() * dpr), qRound(pos_logical.y() * dpr),
      (mods & Qt::ControlModifier) ? 1 : 0, (mods & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
  interactor_->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
}

namespace {

unsigned long PressEvent(Qt::MouseButton b) {
  switch (b) {
    case Qt::LeftButton:
      return vtkCommand::LeftButtonPressEvent;
    case Qt::MiddleButton:
      return vtkCommand::MiddleButtonPressEvent;
    case Qt::RightButton:
      return vtkCommand::RightButtonPressEvent;
    default:
      return vtkCommand::NoEvent;
  }
}

unsigned long ReleaseEvent(Qt::MouseButton b) {
  switch (b) {
    case Qt::LeftButton:
      return vtkCommand::LeftButtonReleaseEvent;
    case Qt::MiddleButton:
      return vtkCommand::MiddleButtonReleaseEvent;
    case Qt::RightButton:
      return vtkCommand::RightButtonReleaseEvent;
    default:
      return vtkCommand::NoEvent;
  }
}

}  // namespace

void VtkGlWidget::mousePressEvent(QMouseEvent* event) {
  const unsigned long id = PressEvent(event->button());
  if (id == vtkCommand::NoEvent || !gl_initialized_) return QWidget::mousePressEvent(event);
  setEventInformation(event->position(), event->modifiers());
  interactor_->InvokeEvent(id, nullptr);
  event->accept();
}

void VtkGlWidget::mouseDoubleClickEvent(QMouseEvent* event) {
  const unsigned long id = PressEvent(event->button());
  if (id == vtkCommand::NoEvent || !gl_initialized_) return QWidget::mouseDoubleClickEvent(event);
  setEventInformation(event->position(), event->modifiers(), 1);
  interactor_->InvokeEvent(id, nullptr);
  event->accept();
}

void VtkGlWidget::mouseReleaseEvent(QMouseEvent* event) {
  const unsigned long id = ReleaseEvent(event->button());
  if (id == vtkCommand::NoEvent || !gl_initialized_) return QWidget::mouseReleaseEvent(event);
  setEventInformation(event->position(), event->modifiers());
  interactor_->InvokeEvent(id, nullptr);
  event->accept();
}

void VtkGlWidget::mouseMoveEvent(QMouseEvent* event) {
  if (!gl_initialized_) return QWidget::mouseMoveEvent(event);
  setEventInformation(event->position(), event->modifiers());
  interactor_->InvokeEvent(vtkCommand::MouseMoveEvent, nullptr);
  event->accept();
}

void VtkGlWidget::wheelEvent(QWheelEvent* event) {
  if (!gl_initialized_ || event->angleDelta().y() == 0) return QWidget::wheelEvent(event);
  setEventInformation(event->position(), event->modifiers());
  interactor_->InvokeEvent(event->angleDelta().y() > 0 ? vtkCommand::MouseWheelForwardEvent
                                                       : vtkCommand::MouseWheelBackwardEvent,
                           nullptr);
  event->accept();
}

void VtkGlWidget::enterEvent(QEnterEvent* event) {
  if (gl_initialized_) {
    setEventInformation(event->position(), QApplication::keyboardModifiers());
    interactor_->InvokeEvent(vtkCommand::EnterEvent, nullptr);
  }
  QWidget::enterEvent(event);
}

void VtkGlWidget::leaveEvent(QEvent* event) {
  if (gl_initialized_) interactor_->InvokeEvent(vtkCommand::LeaveEvent, nullptr);
  QWidget::leaveEvent(event);
}

}  // namespace drillcal::ui
