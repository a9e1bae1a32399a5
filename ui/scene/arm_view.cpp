#include "ui/scene/arm_view.hpp"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <QWheelEvent>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <osg/BlendFunc>
#include <osg/CullFace>
#include <osg/Depth>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LineStipple>
#include <osg/LineWidth>
#include <osg/Material>
#include <osg/MatrixTransform>
#include <osg/ShapeDrawable>
#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>

#include "core/base/units.hpp"

namespace smarm::ui {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadPerDeg = units::kRadPerDeg;
// The scene is in millimetres: the arm is 250 mm across.
constexpr double kMm = 1000.0;
constexpr double kBarTop_C = 200.0;

osg::Vec4 rgba(QColor c, float alpha = 1.0f) {
  return {static_cast<float>(c.redF()), static_cast<float>(c.greenF()),
          static_cast<float>(c.blueF()), alpha};
}

void set_material(osg::Node* node, osg::Vec4 colour) {
  auto* m = new osg::Material;
  m->setDiffuse(osg::Material::FRONT_AND_BACK, colour);
  m->setAmbient(osg::Material::FRONT_AND_BACK, colour * 0.45f);
  m->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.25f, 0.25f, 0.25f, 1.0f));
  m->setShininess(osg::Material::FRONT_AND_BACK, 30.0f);
  m->setAlpha(osg::Material::FRONT_AND_BACK, colour.a());
  node->getOrCreateStateSet()->setAttributeAndModes(m, osg::StateAttribute::ON);
}

// Blending that paints a translucent part over what is behind it and leaves the framebuffer
// opaque: blending alpha too would make the view itself translucent where such a part is, and
// Qt would then show the window's grey through it (the θ_d ghost came out tan).
osg::BlendFunc* over() {
  return new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
}

osg::Geode* solid(osg::Shape* shape, osg::Vec4 colour) {
  auto* d = new osg::ShapeDrawable(shape);
  auto* hints = new osg::TessellationHints;
  hints->setDetailRatio(1.5f);
  d->setTessellationHints(hints);
  auto* g = new osg::Geode;
  g->addDrawable(d);
  set_material(g, colour);
  return g;
}

// A line strip whose vertices and colour change every frame.
osg::Geometry* dynamic_lines(float width, osg::Vec4 colour, bool stipple = false) {
  auto* g = new osg::Geometry;
  g->setUseDisplayList(false);
  g->setUseVertexBufferObjects(true);
  g->setDataVariance(osg::Object::DYNAMIC);
  g->setVertexArray(new osg::Vec3Array);
  auto* colours = new osg::Vec4Array;
  colours->push_back(colour);
  g->setColorArray(colours, osg::Array::BIND_OVERALL);
  g->addPrimitiveSet(new osg::DrawArrays(GL_LINE_STRIP, 0, 0));
  osg::StateSet* ss = g->getOrCreateStateSet();
  ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
  ss->setAttributeAndModes(new osg::LineWidth(width));
  ss->setMode(GL_LINE_SMOOTH, osg::StateAttribute::ON);
  if (stipple) ss->setAttributeAndModes(new osg::LineStipple(2, 0x00FF));
  return g;
}

void set_points(osg::Geometry* g, const std::vector<osg::Vec3>& pts) {
  auto* v = static_cast<osg::Vec3Array*>(g->getVertexArray());
  v->assign(pts.begin(), pts.end());
  v->dirty();
  static_cast<osg::DrawArrays*>(g->getPrimitiveSet(0))->setCount(static_cast<GLsizei>(pts.size()));
  g->dirtyBound();
}

void set_colour(osg::Geometry* g, osg::Vec4 c) {
  auto* colours = static_cast<osg::Vec4Array*>(g->getColorArray());
  (*colours)[0] = c;
  colours->dirty();
}

// A point of the x–z plane (the arm's plane) at depth y.
osg::Vec3 xz(double x, double z, double y = 0.0) {
  return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
}

osg::Matrix rotation_of(double theta_deg) {
  // θ raises the hanging link towards +x: a rotation by −θ about +y.
  return osg::Matrix::rotate(-theta_deg * kRadPerDeg, osg::Vec3(0, 1, 0));
}

}  // namespace

double ArmView::bar_top() const {
  return std::max(kBarTop_C, std::ceil(state_.bar_top_C / 50.0) * 50.0);
}

ArmView::ArmView(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 260);
  setMouseTracking(false);
  setToolTip(
      "Left drag: orbit · right drag: zoom · middle drag: pan · wheel: zoom · "
      "double-click: reset view");
}

ArmView::~ArmView() {
  makeCurrent();
  viewer_ = nullptr;
  window_ = nullptr;
  doneCurrent();
}

void ArmView::set_plant(const PlantParameters& p) {
  plant_ = p;
  geometry_dirty_ = true;
  frame_camera();  // the link's length and its end stops decide what must be in view
  update();
}

void ArmView::set_state(const ArmState& s) {
  state_ = s;
  update();
}

void ArmView::set_safety_limits(double max_temperature_C, double max_stress_MPa) {
  max_temperature_C_ = max_temperature_C;
  max_stress_MPa_ = max_stress_MPa;
  update();
}

void ArmView::reset_view() {
  at_home_ = true;
  frame_camera();
  if (manipulator_) manipulator_->home(0.0);
  update();
}

void ArmView::initializeGL() {
  const double dpr = devicePixelRatioF();
  viewer_ = new osgViewer::Viewer;
  window_ = viewer_->setUpViewerAsEmbeddedInWindow(0, 0, static_cast<int>(width() * dpr),
                                                   static_cast<int>(height() * dpr));
  viewer_->setThreadingModel(osgViewer::Viewer::SingleThreaded);
  viewer_->getCamera()->setClearColor(osg::Vec4(0.93f, 0.95f, 0.98f, 1.0f));
  manipulator_ = new osgGA::TrackballManipulator;
  manipulator_->setAllowThrow(false);
  viewer_->setCameraManipulator(manipulator_, false);
  build_scene();
  viewer_->setSceneData(root_);
  frame_camera();
  manipulator_->home(0.0);
  viewer_->realize();
}

void ArmView::frame_camera() {
  if (!viewer_ || width() <= 0 || height() <= 0) return;
  // A vertical field of 30°, the scene's centre moved to the middle of the area left of the
  // colour bar's strip (which grows with the text): the frustum's sides are off-centre.
  const double w = width();
  const double u = std::clamp((w - kColourBarStripPx * text_scale_) / w, 0.4, 1.0);
  constexpr double kNear = 10.0;
  constexpr double kFar = 5000.0;
  const double top = kNear * std::tan(15.0 * kRadPerDeg);
  const double half = top * w / height();
  const osg::Matrixd projection =
      osg::Matrixd::frustum(-half * u, half * (2.0 - u), -top, top, kNear, kFar);
  viewer_->getCamera()->setProjectionMatrix(projection);
  if (!at_home_ || !manipulator_) return;
  // Home: a little from the left and above, so the joint's depth reads, and far enough that
  // every place the link can be (between its end stops), the base and the wheel are in that
  // area, with a margin.
  const osg::Vec3d centre(-15, 0, -45);
  const osg::Vec3d up(0, 0, 1);
  osg::Vec3d away = osg::Vec3d(-190, -520, 150) - centre;
  const double nearest = away.normalize();
  const double r = plant_.coupler_radius_m * kMm;
  const double L = plant_.link_length_m * kMm;
  const double L0 = plant_.fixed_link_length_m * kMm;
  std::vector<osg::Vec3> reach;
  for (const double x : {-L0 - 19.0, -L0 - 5.0})
    for (const double y : {-35.0, 35.0})
      for (const double z : {-55.0, 55.0}) reach.push_back(xz(x, z, y));
  reach.push_back(xz(-L0 + 14.0, r + 24.0, -8.0));
  const double lo = plant_.theta_min_rad / kRadPerDeg;
  const double hi = plant_.theta_max_rad / kRadPerDeg;
  for (int i = 0; i <= 8; ++i) {
    const double theta = lo + (hi - lo) * i / 8.0;
    for (const double y : {-7.0, 14.0}) reach.push_back(xz(0, -L - 7.0, y) * rotation_of(theta));
  }
  // The reach's box on screen (normalised device coordinates) seen from `eye` towards `at`.
  const double margin = 0.03;
  const double usable_right = 2.0 * u - 1.0 - margin;
  auto box = [&](const osg::Vec3d& at, double distance) {
    const osg::Matrixd m = osg::Matrixd::lookAt(at + away * distance, at, up) * projection;
    QRectF r;
    for (const osg::Vec3& p : reach) {
      const osg::Vec3d ndc = osg::Vec3d(p) * m;  // divided by w
      r = r.united(QRectF(ndc.x(), ndc.y(), 1e-9, 1e-9));
    }
    return r;
  };
  // As near as the home view was, or farther until the box fits the area (x from left to
  // right, y from bottom to top, device coordinates); then turned so that it is in the middle
  // of the area (a pan: the camera and its centre moved together).
  const osg::Vec3d right = (-away ^ up) / (-away ^ up).length();
  const osg::Vec3d cam_up = right ^ -away;
  struct Framing {
    osg::Vec3d at;
    double distance;
  };
  auto frame_in = [&](double left, double right_edge, double bottom, double top_edge) {
    osg::Vec3d at = centre;
    double distance = nearest;
    for (int i = 0; i < 60; ++i) {
      const QRectF r = box(at, distance);
      if (r.width() <= right_edge - left && r.height() <= top_edge - bottom) {
        // NDC to mm at the centre's depth, across and up.
        const double across = distance * half / kNear;
        const double upward = distance * top / kNear;
        at += right * ((r.center().x() - 0.5 * (left + right_edge)) * across) +
              cam_up * ((r.center().y() - 0.5 * (bottom + top_edge)) * upward);
        const QRectF moved = box(at, distance);
        if (moved.left() >= left && moved.right() <= right_edge && moved.top() >= bottom &&
            moved.bottom() <= top_edge)
          break;
      }
      distance *= 1.03;
    }
    return Framing{at, distance};
  };
  // The overlay's readouts (top left) and notes (bottom left) cover what is under them: the
  // arm goes in the area it leaves below the readouts or beside them, whichever shows it
  // larger (at the default text both leave it about as large as the whole area did).
  auto ndc_of = [&](const QRect& r) {
    return std::array<double, 4>{-1.0 + 2.0 * r.left() / w, -1.0 + 2.0 * (r.right() + 1) / w,
                                 1.0 - 2.0 * (r.bottom() + 1) / height(),
                                 1.0 - 2.0 * r.top() / height()};
  };
  std::optional<Framing> best;
  for (const QRect& area : {framed_below_, framed_beside_}) {
    if (area.width() < 0.25 * w || area.height() < 0.25 * height()) continue;
    const auto [l, r, b, t] = ndc_of(area);
    const Framing f = frame_in(l, std::min(r, usable_right), b, t);
    if (!best || f.distance < best->distance) best = f;
  }
  if (!best) best = frame_in(-1.0 + margin, usable_right, -1.0 + margin, 1.0 - margin);
  const auto& [at, distance] = *best;
  manipulator_->setHomePosition(at + away * distance, at, up);
  manipulator_->home(0.0);
}

void ArmView::resizeGL(int w, int h) {
  if (!window_) return;
  const double dpr = devicePixelRatioF();
  const int pw = static_cast<int>(w * dpr);
  const int ph = static_cast<int>(h * dpr);
  window_->resized(0, 0, pw, ph);
  window_->getEventQueue()->windowResize(0, 0, pw, ph);
  viewer_->getCamera()->setViewport(0, 0, pw, ph);
  frame_camera();
}

void ArmView::build_scene() {
  root_ = new osg::Group;
  static_parts_ = new osg::Group;
  root_->addChild(static_parts_);
  link_ = new osg::MatrixTransform;
  ghost_ = new osg::MatrixTransform;
  overlay_ = new osg::MatrixTransform;
  root_->addChild(link_);
  root_->addChild(overlay_);
  root_->addChild(ghost_);
  compared_ = new osg::Group;
  root_->addChild(compared_);

  auto* wire_geode = new osg::Geode;
  glow_ = dynamic_lines(15.0f, osg::Vec4(1.0f, 0.85f, 0.1f, 0.55f));
  osg::StateSet* glow_state = glow_->getOrCreateStateSet();
  glow_state->setMode(GL_BLEND, osg::StateAttribute::ON);
  glow_state->setAttributeAndModes(over());
  glow_state->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0.0, 1.0, false));
  glow_state->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
  wire_ = dynamic_lines(5.0f, osg::Vec4(0.2f, 0.4f, 0.9f, 1.0f));
  wire_geode->addDrawable(wire_);
  root_->addChild(wire_geode);
  auto* glow_geode = new osg::Geode;
  glow_geode->addDrawable(glow_);
  root_->addChild(glow_geode);

  auto* arc_geode = new osg::Geode;
  arc_ = dynamic_lines(2.0f, osg::Vec4(0.25f, 0.25f, 0.3f, 1.0f));
  arc_geode->addDrawable(arc_);
  root_->addChild(arc_geode);
  geometry_dirty_ = true;
}

void ArmView::update_scene() {
  const double r = plant_.coupler_radius_m * kMm;
  const double L = plant_.link_length_m * kMm;
  const double L0 = plant_.fixed_link_length_m * kMm;
  if (geometry_dirty_) {
    geometry_dirty_ = false;
    geometry_dirty_compared_ = true;
    static_parts_->removeChildren(0, static_parts_->getNumChildren());
    link_->removeChildren(0, link_->getNumChildren());
    ghost_->removeChildren(0, ghost_->getNumChildren());
    overlay_->removeChildren(0, overlay_->getNumChildren());
    const osg::Vec4 carbon(0.18f, 0.19f, 0.21f, 1.0f);
    const osg::Vec4 alu(0.72f, 0.74f, 0.78f, 1.0f);
    // Base: a wall plate with the winding wheel, then the fixed link to the joint.
    static_parts_->addChild(solid(new osg::Box(xz(-L0 - 12.0, 0.0), 14.0f, 70.0f, 110.0f), alu));
    static_parts_->addChild(
        solid(new osg::Box(xz(-L0 / 2.0, 0.0, 6.0), static_cast<float>(L0), 8.0f, 8.0f), carbon));
    auto* wheel = new osg::Cylinder(xz(-L0 + 14.0, r + 12.0, -8.0), 12.0f, 5.0f);
    wheel->setRotation(osg::Quat(kPi / 2, osg::Vec3(1, 0, 0)));
    static_parts_->addChild(solid(wheel, alu));
    // The joint: coupler 1 (the SMA wire's, in front) and coupler 2 (the rigid wire's).
    for (double y : {-8.0, 8.0}) {
      auto* c = new osg::Cylinder(xz(0, 0, y), static_cast<float>(r), 5.0f);
      c->setRotation(osg::Quat(kPi / 2, osg::Vec3(1, 0, 0)));
      static_parts_->addChild(solid(c, y < 0 ? osg::Vec4(0.85f, 0.62f, 0.2f, 1.0f) : alu));
    }
    auto* axle = new osg::Cylinder(xz(0, 0, 0), 1.5f, 26.0f);
    axle->setRotation(osg::Quat(kPi / 2, osg::Vec3(1, 0, 0)));
    static_parts_->addChild(solid(axle, carbon));
    // The torsional spring between the couplers: a helix around the axis.
    auto* spring_geode = new osg::Geode;
    auto* spring = dynamic_lines(2.0f, osg::Vec4(0.55f, 0.57f, 0.6f, 1.0f));
    std::vector<osg::Vec3> coil;
    for (int i = 0; i <= 200; ++i) {
      const double a = i / 200.0 * 6.0 * 2 * kPi;
      coil.push_back(xz(0.55 * r * std::cos(a), 0.55 * r * std::sin(a), -5.0 + 10.0 * i / 200.0));
    }
    set_points(spring, coil);
    spring_geode->addDrawable(spring);
    static_parts_->addChild(spring_geode);
    // End-stop marks at θ_min and θ_max.
    for (double th : {plant_.theta_min_rad, plant_.theta_max_rad}) {
      auto* stop = new osg::MatrixTransform(rotation_of(th / kRadPerDeg));
      stop->addChild(solid(new osg::Box(xz(0, -r - 26.0, -14.0), 3.0f, 3.0f, 16.0f),
                           osg::Vec4(0.8f, 0.2f, 0.2f, 1.0f)));
      static_parts_->addChild(stop);
    }
    // The moving link hangs from the joint; the ghost shows where θ_d would put it.
    link_->addChild(
        solid(new osg::Box(xz(0, -L / 2.0, 2.0), 9.0f, 9.0f, static_cast<float>(L)), carbon));
    link_->addChild(
        solid(new osg::Sphere(xz(0, -L, 2.0), 7.0f), osg::Vec4(0.85f, 0.62f, 0.2f, 1.0f)));
    // The θ_d orange of the plots and the readout, flat (shading mixed with the background
    // turns an orange tan), and only its front faces blended (the back ones would darken it).
    auto* ghost_box = new osg::ShapeDrawable(
        new osg::Box(xz(0, -L / 2.0, 2.0), 10.0f, 10.0f, static_cast<float>(L)));
    ghost_box->setColor(osg::Vec4(0.96f, 0.47f, 0.0f, 0.6f));
    auto* ghost = new osg::Geode;
    ghost->addDrawable(ghost_box);
    osg::StateSet* ss = ghost->getOrCreateStateSet();
    ss->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    ss->setAttributeAndModes(new osg::CullFace(osg::CullFace::BACK));
    ss->setMode(GL_BLEND, osg::StateAttribute::ON);
    ss->setAttributeAndModes(over());
    ss->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0.0, 1.0, false));
    ss->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
    ghost_->addChild(ghost);
    // A pinned run's arm: grey and translucent, behind the live one.
    osg::Geode* pinned =
        solid(new osg::Box(xz(0, -L / 2.0, 14.0), 8.0f, 8.0f, static_cast<float>(L)),
              osg::Vec4(0.45f, 0.45f, 0.5f, 0.35f));
    osg::StateSet* ps = pinned->getOrCreateStateSet();
    ps->setMode(GL_BLEND, osg::StateAttribute::ON);
    ps->setAttributeAndModes(over());
    ps->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0.0, 1.0, false));
    ps->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
    overlay_->addChild(pinned);
  }

  link_->setMatrix(rotation_of(state_.theta_deg));
  const bool has_ref = std::isfinite(state_.theta_ref_deg);
  ghost_->setNodeMask(has_ref ? ~0u : 0u);
  if (has_ref) ghost_->setMatrix(rotation_of(state_.theta_ref_deg));
  // Compared arms: rebuilt when their number or colours change, turned every frame.
  std::vector<QColor> colours;
  for (const ComparedArm& c : state_.compared) colours.push_back(c.colour);
  if (colours != compared_colours_ || geometry_dirty_compared_) {
    geometry_dirty_compared_ = false;
    compared_colours_ = colours;
    compared_->removeChildren(0, compared_->getNumChildren());
    for (std::size_t i = 0; i < colours.size(); ++i) {
      auto* t = new osg::MatrixTransform;
      osg::Vec4 c = rgba(colours[i]);
      c.a() = 0.45f;
      // Each a little behind the live arm, so they do not fight for the same pixels.
      osg::Geode* arm = solid(new osg::Box(xz(0, -L / 2.0, 12.0 + 6.0 * static_cast<double>(i)),
                                           7.0f, 7.0f, static_cast<float>(L)),
                              c);
      osg::StateSet* st = arm->getOrCreateStateSet();
      st->setMode(GL_BLEND, osg::StateAttribute::ON);
      st->setAttributeAndModes(over());
      st->setAttributeAndModes(new osg::Depth(osg::Depth::LESS, 0.0, 1.0, false));
      st->setRenderingHint(osg::StateSet::TRANSPARENT_BIN);
      t->addChild(arm);
      compared_->addChild(t);
    }
  }
  for (std::size_t i = 0; i < state_.compared.size(); ++i) {
    auto* t = static_cast<osg::MatrixTransform*>(compared_->getChild(static_cast<unsigned>(i)));
    const double theta = state_.compared[i].theta_deg;
    t->setNodeMask(std::isfinite(theta) ? ~0u : 0u);
    if (std::isfinite(theta)) t->setMatrix(rotation_of(theta));
  }
  const bool has_overlay = std::isfinite(state_.overlay_theta_deg);
  overlay_->setNodeMask(has_overlay ? ~0u : 0u);
  if (has_overlay) overlay_->setMatrix(rotation_of(state_.overlay_theta_deg));

  // The wire: from the winding wheel along the fixed link to the top of coupler 1, then
  // wrapped around it down to its anchor, which turns with the link (angle θ from +x).
  std::vector<osg::Vec3> wire;
  const double y = -11.0;
  const double wheel_x = -L0 + 14.0;
  const double wheel_z = r + 12.0;
  for (int i = 0; i <= 24; ++i) {  // half a turn around the wheel, top to bottom
    const double a = kPi / 2 + kPi * i / 24.0;
    wire.push_back(xz(wheel_x + 12.5 * std::cos(a), wheel_z + 12.5 * std::sin(a), y));
  }
  wire.push_back(xz(0.0, r + 0.5, y));
  const double anchor = state_.theta_deg * kRadPerDeg;  // from +x towards +z
  const int n = 24;
  for (int i = 1; i <= n; ++i) {
    const double a = kPi / 2 + (anchor - kPi / 2) * i / n;
    wire.push_back(xz((r + 0.6) * std::cos(a), (r + 0.6) * std::sin(a), y));
  }
  set_points(wire_, wire);
  const bool hot = state_.temperature_C > max_temperature_C_;
  const bool overstressed = state_.stress_MPa > max_stress_MPa_;
  // The wire keeps its temperature's colour; over the safe temperature it glows yellow,
  // over the safe stress it is drawn dashed.
  set_colour(wire_, rgba(temperature_colour(state_.temperature_C, plant_.T_amb_C, bar_top())));
  osg::StateSet* wire_state = wire_->getOrCreateStateSet();
  if (overstressed) {
    wire_state->setAttributeAndModes(new osg::LineStipple(3, 0x3F3F), osg::StateAttribute::ON);
  } else {
    wire_state->setMode(GL_LINE_STIPPLE, osg::StateAttribute::OFF);
  }
  set_points(glow_, wire);
  glow_->setNodeMask(hot ? ~0u : 0u);

  // The angle arc, from straight down to the link, in front of the joint.
  std::vector<osg::Vec3> arc;
  const double R = 42.0;
  arc.push_back(xz(0, -R - 14.0, -14.0));
  arc.push_back(xz(0, 0, -14.0));
  const int m = std::max(2, static_cast<int>(std::abs(state_.theta_deg) / 2.0));
  for (int i = 0; i <= m; ++i) {
    const double a = -kPi / 2 + state_.theta_deg * kRadPerDeg * i / m;
    arc.push_back(xz(R * std::cos(a), R * std::sin(a), -14.0));
  }
  set_points(arc_, arc);
}

void ArmView::paintGL() {
  if (!viewer_) return;
  // Qt renders into its own framebuffer object, whose id changes on resize.
  window_->setDefaultFboId(defaultFramebufferObject());
  update_scene();
  viewer_->frame();
  draw_overlay();
}

void ArmView::draw_overlay() {
  OverlayContent c{.state = state_,
                   .cold_C = plant_.T_amb_C,
                   .hot_C = bar_top(),
                   .max_temperature_C = max_temperature_C_,
                   .notes = {},
                   .warnings = warnings(),
                   .parts = labels_ ? part_labels_now() : std::vector<PartLabel>{}};
  // A note, not a warning: the actuator saturates (the paper's start-up sits at 10 V). Only
  // an excess the note's one decimal shows: a law at rest asking a hair below 0 V would
  // otherwise read "Saturated at 0.0 V: the controller asks -0.0 V".
  if (std::isfinite(state_.command_V) && std::abs(state_.command_V - state_.voltage_V) >= 0.05) {
    c.notes << QString("Saturated at %1 V: the controller asks %2 V")
                   .arg(state_.voltage_V, 0, 'f', 1)
                   .arg(state_.command_V, 0, 'f', 1);
  }
  QPainter p(this);
  drawn_ = paint_arm_overlay(p, size(), text_scale_, font(), c);
  // The camera keeps the arm in the area the overlay leaves: framed again when it changes
  // (the digits of a readout changing its width by a few pixels do not move the camera).
  auto moved = [](const QRect& a, const QRect& b) {
    return std::abs(a.left() - b.left()) > 24 || std::abs(a.right() - b.right()) > 24 ||
           a.top() != b.top() || a.bottom() != b.bottom();
  };
  if (moved(drawn_.arm_below, framed_below_) || moved(drawn_.arm_beside, framed_beside_)) {
    framed_below_ = drawn_.arm_below;
    framed_beside_ = drawn_.arm_beside;
    frame_camera();
    update();
  }
}

bool ArmView::event(QEvent* e) {
  if (e->type() == QEvent::ToolTip) {
    // A banner's whole text where the pointer is (also when the view is too small to show it).
    const QPoint at = static_cast<QHelpEvent*>(e)->pos();
    for (const auto& [rect, text] : drawn_.banners) {
      if (rect.contains(at)) {
        QToolTip::showText(static_cast<QHelpEvent*>(e)->globalPos(), text, this, rect);
        return true;
      }
    }
    QToolTip::hideText();
    e->ignore();
    return true;
  }
  return QOpenGLWidget::event(e);
}

QStringList ArmView::warnings() const {
  QStringList out = state_.alerts;
  const double lo = plant_.theta_min_rad / kRadPerDeg;
  const double hi = plant_.theta_max_rad / kRadPerDeg;
  if (std::isfinite(state_.theta_ref_deg) &&
      (state_.theta_ref_deg > hi || state_.theta_ref_deg < lo)) {
    out << QString("θ_d %1° is beyond the end stop at %2°: the arm cannot reach it")
               .arg(state_.theta_ref_deg, 0, 'f', 0)
               .arg(state_.theta_ref_deg > hi ? hi : lo, 0, 'f', 0);
  }
  if (state_.theta_deg > hi + 0.5 || state_.theta_deg < lo - 0.5) {
    out << QString("θ = %1° is through an end stop: the parameters are not physical")
               .arg(state_.theta_deg, 0, 'f', 0);
  }
  if (state_.temperature_C > max_temperature_C_) {
    out << QString("Wire above %1 °C (glowing)").arg(max_temperature_C_, 0, 'f', 0);
  }
  if (state_.stress_MPa > max_stress_MPa_) {
    out << QString("Wire stress above %1 MPa (dashed)").arg(max_stress_MPa_, 0, 'f', 0);
  }
  return out;
}

void ArmView::set_text_scale(double scale) {
  text_scale_ = std::clamp(scale, 1.0, 2.5);
  frame_camera();  // the colour bar's strip grows with the text
  update();
}

void ArmView::set_part_labels(bool on) {
  labels_ = on;
  update();
}

std::optional<QPointF> ArmView::project(const osg::Vec3& world) const {
  const osg::Camera* cam = viewer_ ? viewer_->getCamera() : nullptr;
  if (!cam || !cam->getViewport()) return std::nullopt;
  // The manipulator's view, which the camera takes only at the next frame.
  const osg::Matrixd view = manipulator_ ? manipulator_->getInverseMatrix() : cam->getViewMatrix();
  const osg::Vec3d eye = world * view;
  if (eye.z() >= 0.0) return std::nullopt;  // behind the camera
  const osg::Vec3d w =
      world * (view * cam->getProjectionMatrix() * cam->getViewport()->computeWindowMatrix());
  const double dpr = devicePixelRatioF();
  return QPointF(w.x() / dpr, height() - w.y() / dpr);
}

std::vector<PartLabel> ArmView::part_labels_now() const {
  const double r = plant_.coupler_radius_m * kMm;
  const double L = plant_.link_length_m * kMm;
  const double L0 = plant_.fixed_link_length_m * kMm;
  auto turned = [](const osg::Vec3& v, double theta_deg) { return v * rotation_of(theta_deg); };
  struct Part {
    osg::Vec3 at;
    QString text;
    QPointF offset;
  };
  std::vector<Part> parts = {
      {xz(-L0 * 0.45, r + 0.5, -11.0), "SMA wire", {-20, -16}},
      {xz(0, 0, 0), "torsion spring, couplers", {14, 30}},
      {turned(xz(0, -r - 26.0, -14.0), plant_.theta_max_rad / kRadPerDeg), "end stop", {10, 4}},
      {turned(xz(0, -L * 0.75, 2.0), state_.theta_deg), "moving link (θ)", {12, 0}},
  };
  if (std::isfinite(state_.theta_ref_deg)) {
    parts.push_back({turned(xz(0, -L, 14.0), state_.theta_ref_deg), "θ_d (target)", {10, 14}});
  }
  std::vector<PartLabel> out;
  for (const Part& part : parts) {
    if (const auto at = project(part.at)) out.push_back({*at, part.text, part.offset});
  }
  return out;
}

std::optional<QPointF> ArmView::link_tip() const {
  const double L = plant_.link_length_m * kMm;
  return project(xz(0, -L, 2.0) * rotation_of(state_.theta_deg));
}

namespace {
int osg_button(Qt::MouseButton b) {
  switch (b) {
    case Qt::LeftButton:
      return 1;
    case Qt::MiddleButton:
      return 2;
    case Qt::RightButton:
      return 3;
    default:
      return 0;
  }
}
}  // namespace

// Mouse position in the framebuffer's pixels, as OSG's event queue wants it.
static std::pair<float, float> device_point(const QMouseEvent* e, double dpr) {
  return {static_cast<float>(e->x() * dpr), static_cast<float>(e->y() * dpr)};
}

void ArmView::mousePressEvent(QMouseEvent* e) {
  if (!window_) return;
  at_home_ = false;  // the user moves the camera: a resize keeps where they put it
  const auto [x, y] = device_point(e, devicePixelRatioF());
  window_->getEventQueue()->mouseButtonPress(x, y, osg_button(e->button()));
  update();
}

void ArmView::mouseReleaseEvent(QMouseEvent* e) {
  if (!window_) return;
  const auto [x, y] = device_point(e, devicePixelRatioF());
  window_->getEventQueue()->mouseButtonRelease(x, y, osg_button(e->button()));
  update();
}

void ArmView::mouseMoveEvent(QMouseEvent* e) {
  if (!window_) return;
  const auto [x, y] = device_point(e, devicePixelRatioF());
  window_->getEventQueue()->mouseMotion(x, y);
  update();
}

void ArmView::mouseDoubleClickEvent(QMouseEvent*) { reset_view(); }

void ArmView::wheelEvent(QWheelEvent* e) {
  if (!window_) return;
  at_home_ = false;
  window_->getEventQueue()->mouseScroll(e->angleDelta().y() > 0
                                            ? osgGA::GUIEventAdapter::SCROLL_UP
                                            : osgGA::GUIEventAdapter::SCROLL_DOWN);
  update();
}

}  // namespace smarm::ui
