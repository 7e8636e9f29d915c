#include "model_xml.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace flatslide::sim_internal {

namespace {

bool is_box(const ShapeSpec& shape) { return shape.kind == ShapeKind::kRectangle; }

// Doubles printed so that the XML round trip is exact.
std::ostringstream precise_stream() {
  std::ostringstream os;
  os << std::setprecision(17);
  return os;
}

void write_options(std::ostream& os, const SimConfig& config) {
  const PhysicsConfig& p = config.physics;
  os << "<compiler angle='radian' inertiafromgeom='auto'/>\n"
     << "<option timestep='" << p.timestep << "' iterations='" << p.solver_iterations
     << "' tolerance='" << p.solver_tolerance
     << "' solver='Newton' cone='elliptic' impratio='10' jacobian='sparse'/>\n"
     << "<size nconmax='" << p.nconmax << "' njmax='" << p.njmax << "'/>\n"
     << "<visual><global offwidth='640' offheight='480'/></visual>\n";
}

void write_table(std::ostream& os, const SimConfig& config, const TableSpec& table) {
  os << "<geom name='table' type='box' pos='0 0 -0.02' size='" << table.size_x / 2 << ' '
     << table.size_y / 2 << " 0.02' contype='" << kTableBit << "' conaffinity='"
     << (kTableBit | kPadBit) << "' friction='" << config.physics.table_friction
     << " 0.005 0.0001' rgba='0.8 0.7 0.55 1'/>\n";
}

void write_pusher(std::ostream& os, const SimConfig& config) {
  const PusherConfig& p = config.pusher;
  os << "<body name='pusher' pos='0 0 0'>\n"
     << "  <joint name='pusher_x' type='slide' axis='1 0 0' damping='" << p.damping << "'/>\n"
     << "  <joint name='pusher_y' type='slide' axis='0 1 0' damping='" << p.damping << "'/>\n"
     << "  <joint name='pusher_z' type='slide' axis='0 0 1' damping='30'/>\n"
     << "  <inertial pos='0 0 0' mass='" << kPusherMass << "' diaginertia='1e-4 1e-4 1e-4'/>\n"
     << "  <geom name='pad' type='box' size='" << p.pad_size / 2 << ' ' << p.pad_size / 2 << ' '
     << p.pad_height / 2 << "' contype='" << kPadBit << "' conaffinity='0' friction='"
     << config.physics.pad_friction << " 0.005 0.0001' rgba='0.1 0.1 0.1 1'/>\n"
     << "</body>\n";
}

// Edge capsules in rings stacked up the object's side. The bottom ring
// touches the table at the table's edges (table_contacts.cc), vertex spheres
// stand in for it elsewhere; the rings above it touch the table only when
// the object lies on its side or upside down.
void write_edges(std::ostream& os, const ObjectSpec& object, double friction) {
  const double h = object.shape.thickness;
  const double r = edge_radius(object.shape);
  const Polygon inner = inset_convex(footprint(object.shape), r);
  const int rings = edge_rings(object.shape);
  for (int k = 0; k < rings; ++k) {
    const double z = -h / 2 + r + (rings > 1 ? k * (h - 2 * r) / (rings - 1) : 0.0);
    for (size_t i = 0; i < inner.size(); ++i) {
      const Vec2 a = inner[i];
      const Vec2 b = inner[(i + 1) % inner.size()];
      os << "  <geom type='capsule' fromto='" << a.x << ' ' << a.y << ' ' << z << ' ' << b.x
         << ' ' << b.y << ' ' << z << "' size='" << r << "' contype='" << (kTableBit | kObjectBit)
         << "' conaffinity='" << (kObjectBit | kPadBit) << "' friction='" << friction
         << " 0.005 0.0001' group='" << (k == 0 ? kBottomRingGroup : 0) << "'/>\n";
    }
  }
  const int stride = vertex_stride(static_cast<int>(inner.size()));
  const VertexImpedance imp = vertex_impedance(2 * stride);
  for (size_t i = 0; i < inner.size(); i += stride) {
    const Vec2 v = inner[i];
    os << "  <geom type='sphere' pos='" << v.x << ' ' << v.y << ' ' << -h / 2 + r << "' size='"
       << r << "' contype='0' conaffinity='0' friction='" << friction << " 0.005 0.0001' group='"
       << kVertexSphereGroup << "' solref='" << imp.timeconst << " 1' solimp='" << imp.dmin
       << ' ' << imp.dmax << " 0.001 0.5 2'/>\n";
  }
  const double s = plate_half_side(object.shape);
  os << "  <geom type='box' pos='0 0 " << h / 2 - kPlateHalfHeight << "' size='" << s << ' '
     << s << ' ' << kPlateHalfHeight << "' contype='0' conaffinity='" << kPadBit << "'/>\n";
}

void write_object(std::ostream& os, const SimConfig& config, const ObjectSpec& object,
                  int index) {
  const MassProperties mp = mass_properties(object);
  const double h = object.shape.thickness;
  os << "<body name='" << object_body_name(index) << "' pos='" << object.pose.x << ' '
     << object.pose.y << ' ' << h / 2 + kSpawnLift << "' euler='0 0 " << object.pose.yaw
     << "'>\n  <freejoint/>\n"
     << "  <inertial pos='0 0 0' mass='" << mp.mass << "' fullinertia='" << mp.ixx << ' '
     << mp.iyy << ' ' << mp.izz << ' ' << mp.ixy << " 0 0'/>\n";
  if (is_box(object.shape)) {
    os << "  <geom type='box' size='" << object.shape.size_a / 2 << ' '
       << object.shape.size_b / 2 << ' ' << h / 2 << "' contype='" << (kTableBit | kObjectBit)
       << "' conaffinity='" << (kObjectBit | kPadBit) << "' friction='"
       << config.physics.table_friction << " 0.005 0.0001'/>\n";
  } else {
    write_edges(os, object, config.physics.table_friction);
  }
  os << "</body>\n";
}

}  // namespace

MassProperties mass_properties(const ObjectSpec& object) {
  const Polygon poly = footprint(object.shape);
  const double h = object.shape.thickness;
  const double rho = object.density;
  const AreaMoments am = area_moments(poly);
  MassProperties mp;
  mp.mass = rho * h * area(poly);
  // Prism of thickness h: I_xx = rho h (∫y² dA) + m h²/12, likewise yy;
  // I_zz = rho h (∫x² + y² dA); product I_xy = -rho h ∫xy dA.
  mp.ixx = rho * h * am.ixx + mp.mass * h * h / 12;
  mp.iyy = rho * h * am.iyy + mp.mass * h * h / 12;
  mp.izz = rho * h * (am.ixx + am.iyy);
  mp.ixy = -rho * h * am.ixy;
  return mp;
}

VertexImpedance vertex_impedance(int m) {
  const auto merged = [m](double d) { return m * d / (1 + (m - 1) * d); };
  const double dmax = merged(0.95);
  return {merged(0.9), dmax, 0.02 * 0.95 / dmax};
}

int vertex_stride(int n) {
  int stride = 1;
  while (n / stride > kMaxVertexSpheres && n % (2 * stride) == 0) stride *= 2;
  return stride;
}

int inner_contype(int group, int contype) {
  if (group == kBottomRingGroup) return contype & ~kTableBit;
  if (group == kVertexSphereGroup) return kTableBit;
  return contype;
}

double edge_radius(const ShapeSpec& shape) {
  const double h = shape.thickness;
  const double clearance = inner_clearance_convex(footprint(shape), Vec2{});
  const double rolling_limit = std::max(kMinEdgeRadius, clearance - kSupportPerThickness * h);
  return std::min(h / 2, rolling_limit);
}

int edge_rings(const ShapeSpec& shape) {
  const double h = shape.thickness;
  const double r = edge_radius(shape);
  // Neighbouring rings overlap or touch: no gap in the side.
  return 1 + static_cast<int>(std::ceil((h - 2 * r) / (2 * r) - 1e-9));
}

double plate_half_side(const ShapeSpec& shape) {
  const Polygon inner = inset_convex(footprint(shape), edge_radius(shape));
  return 0.95 * inner_clearance_convex(inner, Vec2{}) / std::sqrt(2.0);
}

std::string object_body_name(int index) { return "obj" + std::to_string(index); }

std::string scene_xml(const SimConfig& config, const Scene& scene) {
  std::ostringstream os = precise_stream();
  os << "<mujoco model='flatslide'>\n";
  write_options(os, config);
  os << "<worldbody>\n";
  write_table(os, config, scene.table);
  write_pusher(os, config);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    write_object(os, config, scene.objects[i], static_cast<int>(i));
  }
  os << "</worldbody>\n</mujoco>\n";
  return os.str();
}

}  // namespace flatslide::sim_internal
