#include "flatslide/sim_camera.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "camera_xml.h"
#include "egl_context.h"

namespace flatslide {
namespace {

// MuJoCo renders an ideal pinhole with square pixels centred on the image.
void check_renderable(const CameraModel& c) {
  const std::string why = validate_camera(c);
  if (!why.empty()) throw std::runtime_error("sim camera: " + why);
  const bool square = std::abs(c.fx - c.fy) <= 1e-6 * c.fy;
  const bool centred = std::abs(c.cx - (c.width / 2.0 - 0.5)) < 1e-6 &&
                       std::abs(c.cy - (c.height / 2.0 - 0.5)) < 1e-6;
  bool distorted = false;
  for (double k : c.distortion) distorted = distorted || k != 0;
  if (!square || !centred || distorted) {
    throw std::runtime_error(
        "sim camera: MuJoCo renders only fx == fy, (cx, cy) = (width/2 - 0.5, height/2 - 0.5) and no "
        "distortion");
  }
}

mjModel* load_model(const camera_detail::CameraXml& x) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  auto add = [&vfs](const std::string& name, const void* data, size_t size) {
    if (mj_makeEmptyFileVFS(&vfs, name.c_str(), static_cast<int>(size)) != 0) {
      throw std::runtime_error("sim camera: MuJoCo's VFS refused " + name);
    }
    std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, name.c_str())], data, size);
  };
  add("camera.xml", x.xml.data(), x.xml.size());
  for (const auto& [name, png] : x.files) add(name, png.data(), png.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML("camera.xml", &vfs, error, sizeof error);
  mj_deleteVFS(&vfs);
  if (!m) throw std::runtime_error(std::string("sim camera: the visual model does not compile: ") + error);
  return m;
}

}  // namespace

struct SimCamera::Impl {
  CameraModel camera;
  int objects = 0;
  std::vector<int> mocap;  // each object's mocap index
  mjModel* model = nullptr;
  mjData* data = nullptr;
  mjvScene scene;
  mjvCamera view;
  mjvOption option;
  mjrContext context;
  std::vector<unsigned char> rgb;

  ~Impl() {
    camera_detail::make_gl_current();
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
  }
};

SimCamera::SimCamera(const CameraModel& camera, const SimCameraSetup& setup) : impl_(new Impl) {
  check_renderable(camera);
  Impl& s = *impl_;
  s.camera = camera;
  s.objects = static_cast<int>(setup.scene.objects.size());
  mjv_defaultScene(&s.scene);
  mjr_defaultContext(&s.context);
  camera_detail::make_gl_current();
  s.model = load_model(camera_detail::camera_xml(camera, setup));
  s.data = mj_makeData(s.model);
  for (int i = 0; i < s.objects; ++i) {
    const int body = mj_name2id(s.model, mjOBJ_BODY, ("object_" + std::to_string(i)).c_str());
    s.mocap.push_back(s.model->body_mocapid[body]);
  }
  mjv_defaultCamera(&s.view);
  mjv_defaultOption(&s.option);
  s.view.type = mjCAMERA_FIXED;
  s.view.fixedcamid = mj_name2id(s.model, mjOBJ_CAMERA, "top");
  mjv_makeScene(s.model, &s.scene, 2000);
  mjr_makeContext(s.model, &s.context, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &s.context);
  if (s.context.currentBuffer != mjFB_OFFSCREEN || s.context.offWidth < camera.width ||
      s.context.offHeight < camera.height) {
    throw std::runtime_error("sim camera: no offscreen buffer of " + std::to_string(camera.width) + "x" +
                             std::to_string(camera.height));
  }
  s.rgb.resize(size_t(camera.width) * camera.height * 3);
}

SimCamera::~SimCamera() = default;

cv::Mat SimCamera::render(const std::vector<ObjectState>& states) {
  Impl& s = *impl_;
  if (static_cast<int>(states.size()) != s.objects) {
    throw std::invalid_argument("sim camera: " + std::to_string(states.size()) + " states for " +
                                std::to_string(s.objects) + " objects");
  }
  for (int i = 0; i < s.objects; ++i) {
    const int mocap = s.mocap[i];
    const ObjectState& st = states[i];
    // A fallen object is moved out of sight, below the floor.
    const double z = st.fell ? -5.0 : 0.0;
    mjtNum* pos = s.data->mocap_pos + 3 * mocap;
    mjtNum* quat = s.data->mocap_quat + 4 * mocap;
    pos[0] = st.pose.x;
    pos[1] = st.pose.y;
    pos[2] = z;
    quat[0] = std::cos(st.pose.yaw / 2);
    quat[1] = quat[2] = 0;
    quat[3] = std::sin(st.pose.yaw / 2);
  }
  mj_forward(s.model, s.data);
  camera_detail::make_gl_current();
  mjv_updateScene(s.model, s.data, &s.option, nullptr, &s.view, mjCAT_ALL, &s.scene);
  const mjrRect viewport = {0, 0, s.camera.width, s.camera.height};
  mjr_render(viewport, &s.scene, &s.context);
  mjr_readPixels(s.rgb.data(), nullptr, viewport, &s.context);
  cv::Mat rgb(s.camera.height, s.camera.width, CV_8UC3, s.rgb.data()), bgr;
  cv::flip(rgb, bgr, 0);  // OpenGL's rows run bottom-up
  cv::cvtColor(bgr, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

double fitting_tag_size(const ShapeSpec& shape, double max_size, double margin_m) {
  const double clearance = inner_clearance_convex(footprint(shape), {0, 0}) - margin_m;
  // The printed square (black square plus its white cell each side) must
  // fit in the circle of radius `clearance`: half its diagonal at most.
  const double size = clearance * std::sqrt(2.0) / kTagPrintMargin;
  return size <= 0 ? 0 : std::min(size, max_size);
}

}  // namespace flatslide
