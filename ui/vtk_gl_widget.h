#pragma once

#include <QOpenGLWidget>
#include <QString>
#include <QSurfaceFormat>
#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkObject;

namespace drillcal::ui {

// The surface format VTK's OpenGL2 backend needs: OpenGL 3.2 core, 24-bit depth, 8-bit stencil,
// no multisampling (VTK renders into its own framebuffer and blits).
QSurfaceFormat VtkSurfaceFormat();

// Sets VtkSurfaceFormat() as the default format and, when `share_contexts`,
// Qt::AA_ShareOpenGLContexts; call once in main() before the QApplication is constructed (Slicer's
// preInitializeApplication). Sharing makes Qt create a global OpenGL context inside the
// QApplication constructor (measured here with Mesa llvmpipe: about 0.4 to 1 s); VtkGlWidget does
// not need it, because it releases and rebuilds VTK's GL objects when its context is replaced
// (re-parenting).
void PreInitializeOpenGl(bool share_contexts = true);

// Empty when an OpenGL context of at least `required`'s version and profile can be created and
// made current on this platform; otherwise one sentence for the operator saying what is missing.
// DRILLCAL_NO_OPENGL=1 in the environment forces the failure (for machines with broken drivers).
QString ProbeOpenGl(const QSurfaceFormat& required = VtkSurfaceFormat());

// A QOpenGLWidget hosting a vtkGenericOpenGLRenderWindow (after VTK's QVTKOpenGLNativeWidget):
// VTK renders into the widget's context and its image is blitted into defaultFramebufferObject().
// Mouse and wheel events go, in device pixels, to a vtkGenericRenderWindowInteractor with a
// trackball-camera style (left rotate, middle/shift-left pan, right/wheel zoom).
class VtkGlWidget : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit VtkGlWidget(QWidget* parent = nullptr);
  ~VtkGlWidget() override;

  // The render window; add renderers to it. Owned by the widget.
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  // The interactor that receives the forwarded Qt events. Owned by the widget.
  vtkGenericRenderWindowInteractor* interactor() const;
  // Non-empty once initializeGL found the context unusable (too old, or VTK refused it).
  QString failureMessage() const { return failure_; }

 signals:
  // The GL context turned out unusable; `message` is a sentence for the operator.
  void openGlFailed(const QString& message);

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void cleanupContext();
  void updateSize();
  void onVtkEvent(vtkObject* caller, unsigned long event_id, void* call_data);
  // Sets the interactor's position and modifiers from a Qt position in logical pixels.
  void setEventInformation(const QPointF& pos_logical, Qt::KeyboardModifiers mods, int repeat = 0);
  void fail(const QString& message);

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> render_window_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  bool gl_initialized_ = false;
  bool in_paint_ = false;
  QString failure_;
  unsigned long observer_tags_[4] = {0, 0, 0, 0};
};

}  // namespace drillcal::ui
