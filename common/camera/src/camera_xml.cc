#include "camera_xml.h"

#include <cmath>
#include <set>
#include <sstream>

#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace flatslide::camera_detail {
namespace {

constexpr double kPrintThickness = 0.0002;  // m, the paper a tag is printed on

// Object colours: far from the table's wood, the floor's grey and each
// other.
const char* const kPalette[] = {"0.20 0.35 0.75 1", "0.75 0.20 0.20 1", "0.20 0.60 0.30 1",
                                "0.85 0.60 0.10 1", "0.50 0.25 0.60 1", "0.10 0.55 0.60 1",
                                "0.55 0.55 0.55 1", "0.80 0.35 0.55 1", "0.95 0.95 0.90 1"};

std::vector<unsigned char> tag_png(int id) {
  const cv::Ptr<cv::aruco::Dictionary> dict =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_APRILTAG_36h11);
  cv::Mat marker, printed;
  cv::aruco::drawMarker(dict, id, 128, marker, 1);
  cv::copyMakeBorder(marker, printed, 16, 16, 16, 16, cv::BORDER_CONSTANT, cv::Scalar(255));
  // On a box's top face MuJoCo shows a 2d texture upright from above (image
  // x along the body's x axis; SimCameraTest checks the yaw).
  cv::Mat colour;  // MuJoCo's loader expects RGB PNGs
  cv::cvtColor(printed, colour, cv::COLOR_GRAY2BGR);
  std::vector<unsigned char> png;
  cv::imencode(".png", colour, png);
  return png;
}

// MuJoCo quaternion (w x y z) of a rotation matrix.
cv::Vec4d quaternion(const cv::Matx33d& r) {
  const double w = std::sqrt(std::max(0.0, 1 + r(0, 0) + r(1, 1) + r(2, 2))) / 2;
  const double x = std::copysign(std::sqrt(std::max(0.0, 1 + r(0, 0) - r(1, 1) - r(2, 2))) / 2, r(2, 1) - r(1, 2));
  const double y = std::copysign(std::sqrt(std::max(0.0, 1 - r(0, 0) + r(1, 1) - r(2, 2))) / 2, r(0, 2) - r(2, 0));
  const double z = std::copysign(std::sqrt(std::max(0.0, 1 - r(0, 0) - r(1, 1) + r(2, 2))) / 2, r(1, 0) - r(0, 1));
  return {w, x, y, z};
}

void camera_element(std::ostream& o, const CameraModel& c) {
  // MuJoCo's camera frame: x right, y up, looking along -z; OpenCV's: y
  // down, z forward.
  const cv::Matx33d flip(1, 0, 0, 0, -1, 0, 0, 0, -1);
  const cv::Vec4d q = quaternion(c.table_from_camera() * flip);
  const double fovy = 2 * std::atan(c.height / 2.0 / c.fy) * 180 / M_PI;
  o << "    <camera name='top' pos='" << c.position[0] << ' ' << c.position[1] << ' ' << c.position[2]
    << "' quat='" << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << "' fovy='" << fovy << "'/>\n";
}

void tag_assets(std::ostream& o, int id, CameraXml& out) {
  const std::string name = "tag_" + std::to_string(id);
  out.files.push_back({name + ".png", tag_png(id)});
  o << "    <texture name='" << name << "' type='2d' file='" << name << ".png'/>\n"
    << "    <material name='" << name << "' texture='" << name << "' specular='0' shininess='0'/>\n";
}

void object_mesh(std::ostream& o, int i, const ShapeSpec& shape) {
  o << "    <mesh name='object_" << i << "' vertex='";
  for (const Vec2& v : footprint(shape)) {
    o << v.x << ' ' << v.y << " 0 " << v.x << ' ' << v.y << ' ' << shape.thickness << ' ';
  }
  o << "'/>\n";
}

void object_body(std::ostream& o, int i, const ObjectSpec& object, const ObjectTagPrint* tag) {
  o << "    <body name='object_" << i << "' mocap='true'>\n"
    << "      <geom type='mesh' mesh='object_" << i << "' rgba='" << kPalette[i % 9] << "'/>\n";
  if (tag && tag->id >= 0) {
    const double half = tag->size * kTagPrintMargin / 2;
    o << "      <geom type='box' size='" << half << ' ' << half << ' ' << kPrintThickness / 2 << "' pos='"
      << tag->in_body.x << ' ' << tag->in_body.y << ' ' << object.shape.thickness + kPrintThickness / 2
      << "' euler='0 0 " << tag->in_body.yaw << "' material='tag_" << tag->id << "'/>\n";
  }
  o << "    </body>\n";
}

}  // namespace

CameraXml camera_xml(const CameraModel& camera, const SimCameraSetup& setup) {
  CameraXml out;
  std::ostringstream o;
  o.precision(9);
  const TableSpec& table = setup.scene.table;
  o << "<mujoco model='sim_camera'>\n  <compiler angle='radian'/>\n"
    << "  <visual>\n    <global offwidth='" << camera.width << "' offheight='" << camera.height << "'/>\n"
    << "    <quality offsamples='0' shadowsize='0'/>\n"
    << "    <headlight ambient='0.45 0.45 0.45' diffuse='0.45 0.45 0.45' specular='0 0 0'/>\n"
    << "    <map znear='0.01' zfar='50'/>\n  </visual>\n  <asset>\n";
  std::set<int> ids;  // a tag printed twice shares its texture
  for (const TableTagPrint& t : setup.table_tags) {
    if (ids.insert(t.id).second) tag_assets(o, t.id, out);
  }
  for (const ObjectTagPrint& t : setup.object_tags) {
    if (t.id >= 0 && ids.insert(t.id).second) tag_assets(o, t.id, out);
  }
  for (size_t i = 0; i < setup.scene.objects.size(); ++i) {
    object_mesh(o, static_cast<int>(i), setup.scene.objects[i].shape);
  }
  o << "  </asset>\n  <worldbody>\n"
    << "    <geom name='floor' type='plane' size='3 3 0.1' pos='0 0 -0.75' rgba='0.25 0.25 0.27 1'/>\n"
    << "    <geom name='table' type='box' size='" << table.size_x / 2 << ' ' << table.size_y / 2
    << " 0.02' pos='0 0 -0.02' rgba='0.80 0.70 0.55 1'/>\n";
  for (const TableTagPrint& t : setup.table_tags) {
    const double half = t.size * kTagPrintMargin / 2;
    o << "    <geom type='box' size='" << half << ' ' << half << ' ' << kPrintThickness / 2 << "' pos='" << t.at.x
      << ' ' << t.at.y << ' ' << kPrintThickness / 2 << "' material='tag_" << t.id << "'/>\n";
  }
  for (size_t i = 0; i < setup.scene.objects.size(); ++i) {
    object_body(o, static_cast<int>(i), setup.scene.objects[i],
                i < setup.object_tags.size() ? &setup.object_tags[i] : nullptr);
  }
  camera_element(o, camera);
  o << "  </worldbody>\n</mujoco>\n";
  out.xml = o.str();
  return out;
}

}  // namespace flatslide::camera_detail
