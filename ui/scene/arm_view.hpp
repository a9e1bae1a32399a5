// The live 3D view of the arm: OpenSceneGraph inside a QOpenGLWidget through
// osgViewer::GraphicsWindowEmbedded (a thin adapter of our own: the default FBO id set on
// every paint, a single-threaded viewer, the compatibility profile). Geometry
// comes from the plant parameters; the state from the latest sample.
#pragma once

#include <QColor>
#include <QImage>
#include <QOpenGLWidget>
#include <QRectF>
#include <QStringList>
#include <limits>
#include <optional>
#include <osg/Vec3>
#include <osg/ref_ptr>
#include <utility>
#include <vector>

#include "core/model/parameters.hpp"
#include "ui/scene/arm_overlay.hpp"
#include "ui/scene/arm_state.hpp"

namespace osg {
class Geometry;
class Group;
class MatrixTransform;
}  // namespace osg
namespace osgGA {
class TrackballManipulator;
}
namespace osgViewer {
class GraphicsWindowEmbedded;
class Viewer;
}  // namespace osgViewer

namespace smarm::ui {

class ArmView : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit ArmView(QWidget* parent = nullptr);
  ~ArmView() override;

  void set_plant(const PlantParameters& p);
  void set_state(const ArmState& s);
  /// Temperatures above this colour the wire as a warning, stresses above the other too.
  void set_safety_limits(double max_temperature_C, double max_stress_MPa);
  const ArmState& state() const { return state_; }
  /// The colour bar's top now, °C (from the state's bar_top_C).
  double bar_top() const;
  /// Names the parts in the view (the wire, the spring, the couplers, the end stops, the θ_d
  /// ghost), each beside where it is drawn.
  void set_part_labels(bool on);
  /// Presentation: the readouts, the colour bar, the notes and the labels this much larger
  /// (1 … 2.5).
  void set_text_scale(double scale);
  double text_scale() const { return text_scale_; }
  bool part_labels() const { return labels_; }
  /// The warnings shown now, top to bottom: the state's alerts, then the view's own ("θ_d 95° is
  /// beyond the end stop at 85°", …).
  QStringList warnings() const;
  /// The banners (notes and warnings) as last drawn: where each is, in the widget's pixels,
  /// and its whole text (a banner wraps rather than cut its text; its tooltip repeats it).
  const std::vector<std::pair<QRect, QString>>& banners() const { return drawn_.banners; }
  /// Where the readouts, the colour bar, the parts' names and the banners were last drawn.
  const OverlayLayout& overlay() const { return drawn_; }
  /// Where the tip of the moving link (the centre of its ball) is in the widget now, px;
  /// nothing before the view is set up.
  std::optional<QPointF> link_tip() const;

 public slots:
  void reset_view();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  bool event(QEvent* e) override;

 private:
  void build_scene();
  void update_scene();
  void draw_overlay();
  /// The parts draw_overlay() names: where each is and its name.
  std::vector<PartLabel> part_labels_now() const;
  /// The projection and, while the view is at its home, the camera's distance: the arm at
  /// every angle between its end stops in the area the overlay leaves (left of the colour
  /// bar, clear of the readouts and a note).
  void frame_camera();
  /// Where a point of the scene (mm) is in the widget, or nothing when behind the camera.
  std::optional<QPointF> project(const osg::Vec3& world) const;
  bool labels_ = true;
  double text_scale_ = 1.0;
  OverlayLayout drawn_;  ///< Where the overlay was last drawn.
  QRect framed_below_;   ///< The overlay's areas for the arm the camera was framed in.
  QRect framed_beside_;
  bool at_home_ = true;  ///< The camera has not been moved since the last reset.

  PlantParameters plant_;
  ArmState state_;
  double max_temperature_C_ = 150.0;
  double max_stress_MPa_ = 200.0;
  bool geometry_dirty_ = true;
  bool geometry_dirty_compared_ = true;

  osg::ref_ptr<osgViewer::Viewer> viewer_;
  osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> window_;
  osg::ref_ptr<osgGA::TrackballManipulator> manipulator_;
  osg::ref_ptr<osg::Group> root_;
  osg::ref_ptr<osg::Group> static_parts_;
  osg::ref_ptr<osg::MatrixTransform> link_;
  osg::ref_ptr<osg::MatrixTransform> ghost_;
  osg::ref_ptr<osg::MatrixTransform> overlay_;
  osg::ref_ptr<osg::Group> compared_;     ///< One transform per compared arm.
  std::vector<QColor> compared_colours_;  ///< What compared_ was built for.
  osg::ref_ptr<osg::Geometry> wire_;
  osg::ref_ptr<osg::Geometry> glow_;
  osg::ref_ptr<osg::Geometry> arc_;
};

}  // namespace smarm::ui
