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

/// What the view shows of one instant.
/// Compare mode: another controller's arm, drawn translucent in its colour.
struct ComparedArm {
  double theta_deg = 0.0;
  QColor colour;
  QString label;  ///< The run's label in files (its CSV columns' group): "pid_2".
  QString name;   ///< What the readout calls it: "PID 2".
};

struct ArmState {
  double theta_deg = 0.0;
  double theta_ref_deg = 0.0;  ///< NaN: no reference, no ghost.
  double temperature_C = 25.0;
  double stress_MPa = 0.0;
  double voltage_V = 0.0;
  double command_V = 0.0;  ///< What the controller asks; beyond a limit, a note says so.
  double t_s = 0.0;
  /// The colour bar's top, °C: at least 200, the run's peak rounded up (so that a 350 °C
  /// start-up is on the scale, not clipped).
  double bar_top_C = 200.0;
  double overlay_theta_deg = std::numeric_limits<double>::quiet_NaN();  ///< A pinned run's θ.
  /// Compare mode: the other controllers' arms, each a translucent link in its colour.
  std::vector<ComparedArm> compared{};
  QColor own_colour{};  ///< Compare mode: this run's colour and name in the readout.
  QString own_name{};
};

/// Ambient blue to hot red, for the wire and the colour bar.
QColor temperature_colour(double T_C, double cold_C, double hot_C);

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
  /// The warnings shown now, top to bottom ("θ_d 95° is beyond the end stop at 85°", …).
  QStringList warnings() const;
  /// The banners (notes and warnings) as last drawn: where each is, in the widget's pixels,
  /// and its whole text (a banner wraps rather than cut its text; its tooltip repeats it).
  const std::vector<std::pair<QRect, QString>>& banners() const { return banners_; }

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
  /// The labels of draw_overlay(), each clear of the colour bar and of `readouts`.
  void draw_part_labels(QPainter& p, int logical_width, const QRectF& readouts);
  /// Where a point of the scene (mm) is in the widget, or nothing when behind the camera.
  std::optional<QPointF> project(const osg::Vec3& world) const;
  bool labels_ = true;
  double text_scale_ = 1.0;
  std::vector<std::pair<QRect, QString>> banners_;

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
